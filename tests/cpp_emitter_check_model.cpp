// One model's part of its checker (cpp_emitter_check.cpp): its two generated
// headers, compiled here with -Wall -Wextra -Wpedantic -Werror, behind the function
// pointers of cpp_emitter_check.hpp. EOM_MODEL_PATH names the model file.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <cstring>
#include <type_traits>

#include "baked.hpp"
#include "cpp_emitter_check.hpp"
#include "runtime.hpp"
#include "support/interval_scalar.hpp"

namespace {

template <class Parameters>
Parameters parameters(const double* p) {
    static_assert(std::is_trivially_copyable<Parameters>::value, "Parameters is a plain struct of doubles");
    Parameters out;
    if (p) std::memcpy(static_cast<void*>(&out), p, sizeof out);
    return out;
}

template <class Parameters>
std::vector<double> defaults() {
    const Parameters p{};
    std::vector<double> out(sizeof p / sizeof(double));
    if (!out.empty()) std::memcpy(out.data(), static_cast<const void*>(&p), out.size() * sizeof(double));
    return out;
}

// Every function template of the runtime header instantiated with Scalar, at the
// parameters `p`: the outputs in the layout of OutputsLayout. `lift` turns a double
// input entry (index k of q, qd, qdd, tau: 0, n, 2n, 3n) into a Scalar.
template <class Scalar, class Lift>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> all_outputs(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                     const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau,
                                                     const Lift& lift,
                                                     const eom::check_runtime::ParametersT<Scalar>& p = {}) {
    namespace ns = eom::check_runtime;
    constexpr int n = ns::dof;
    ns::VectorT<Scalar> qs, qds, qdds, taus;
    for (int i = 0; i < n; ++i) {
        qs[i] = lift(q[i], i);
        qds[i] = lift(qd[i], n + i);
        qdds[i] = lift(qdd[i], 2 * n + i);
        taus[i] = lift(tau[i], 3 * n + i);
    }
    const eomgen::test::OutputsLayout at{n};
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> out(at.size());
    // Written into `out` directly by the function templates, deduced from the
    // arguments (no explicit <Scalar>).
    const ns::MatrixT<Scalar> M = ns::mass_matrix(qs, p);
    const ns::MatrixT<Scalar> C = ns::coriolis(qs, qds, p);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            out[at.M() + j * n + i] = M(i, j);
            out[at.C() + j * n + i] = C(i, j);
        }
    out.segment(at.H(), n) = ns::bias(qs, qds, p);
    out.segment(at.G(), n) = ns::gravity(qs, p);
    out.segment(at.tau(), n) = ns::inverse_dynamics(qs, qds, qdds, p);
    out.segment(at.qdd(), n) = ns::forward_dynamics(qs, qds, taus, p);
    out[at.T()] = ns::kinetic_energy(qs, qds, p);
    out[at.V()] = ns::potential_energy(qs, p);
    return out;
}

Eigen::MatrixXd in_double(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd& tau) {
    return all_outputs<double>(q, qd, qdd, tau, [](double x, int) { return x; });
}

Eigen::MatrixXd in_float(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                         const Eigen::VectorXd& tau) {
    return all_outputs<float>(q, qd, qdd, tau, [](double x, int) { return static_cast<float>(x); }).cast<double>();
}

Eigen::MatrixXd in_interval(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                            const Eigen::VectorXd& tau) {
    using eomgen::test::Interval;
    const auto out = all_outputs<Interval>(q, qd, qdd, tau, [](double x, int) { return Interval(x); });
    Eigen::MatrixXd bounds(out.size(), 2);
    for (Eigen::Index i = 0; i < out.size(); ++i) bounds.row(i) << out[i].lower(), out[i].upper();
    return bounds;
}

Eigen::MatrixXd in_autodiff(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                            const Eigen::VectorXd& tau) {
    using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
    const int n = eom::check_runtime::dof;
    // The defaults with derivative vectors of the same size as the inputs': Eigen's
    // AutoDiffScalar cannot mix an empty derivative vector (a constant's) with a
    // sized one inside a nested expression. ParametersT holds only Scalar members.
    eom::check_runtime::ParametersT<AD> p{};
    static_assert(std::is_standard_layout<decltype(p)>::value, "ParametersT is a plain struct");
    const std::size_t members = sizeof(eom::check_runtime::Parameters) / sizeof(double);
    if (sizeof p == members * sizeof(AD))
        for (std::size_t i = 0; i < members; ++i) reinterpret_cast<AD*>(&p)[i].derivatives() = Eigen::VectorXd::Zero(2 * n);
    const auto out = all_outputs<AD>(
        q, qd, qdd, tau,
        [n](double x, int k) { return k < 2 * n ? AD(x, 2 * n, k) : AD(x, Eigen::VectorXd::Zero(2 * n)); }, p);
    Eigen::MatrixXd values(out.size(), 1 + 2 * n);
    for (Eigen::Index i = 0; i < out.size(); ++i) {
        values(i, 0) = out[i].value();
        // A constant output (no dependence on any input) has no derivative vector.
        if (out[i].derivatives().size() == 2 * n)
            values.row(i).tail(2 * n) = out[i].derivatives().transpose();
        else
            values.row(i).tail(2 * n).setZero();
    }
    return values;
}

}  // namespace

// The functions of namespace NS as GeneratedFunctions.
#define EOMGEN_CHECK_FUNCTIONS(NS)                                                                          \
    [] {                                                                                                    \
        using V = Eigen::VectorXd;                                                                          \
        using P = NS::Parameters;                                                                           \
        eomgen::test::GeneratedFunctions f;                                                                 \
        f.dof = NS::dof;                                                                                    \
        f.parameter_bytes = sizeof(P);                                                                      \
        f.defaults = defaults<P>();                                                                         \
        f.mass_matrix = [](const V& q, const double* p) -> Eigen::MatrixXd {                                \
            return NS::mass_matrix(q, parameters<P>(p));                                                    \
        };                                                                                                  \
        f.bias = [](const V& q, const V& qd, const double* p) -> V { return NS::bias(q, qd, parameters<P>(p)); }; \
        f.gravity = [](const V& q, const double* p) -> V { return NS::gravity(q, parameters<P>(p)); };       \
        f.coriolis = [](const V& q, const V& qd, const double* p) -> Eigen::MatrixXd {                      \
            return NS::coriolis(q, qd, parameters<P>(p));                                                   \
        };                                                                                                  \
        f.inverse_dynamics = [](const V& q, const V& qd, const V& qdd, const double* p) -> V {              \
            return NS::inverse_dynamics(q, qd, qdd, parameters<P>(p));                                      \
        };                                                                                                  \
        f.forward_dynamics = [](const V& q, const V& qd, const V& tau, const double* p) -> V {              \
            return NS::forward_dynamics(q, qd, tau, parameters<P>(p));                                      \
        };                                                                                                  \
        f.kinetic_energy = [](const V& q, const V& qd, const double* p) {                                   \
            return NS::kinetic_energy(q, qd, parameters<P>(p));                                             \
        };                                                                                                  \
        f.potential_energy = [](const V& q, const double* p) { return NS::potential_energy(q, parameters<P>(p)); }; \
        return f;                                                                                           \
    }()

namespace eomgen::test {

const char* const kModelPath = EOM_MODEL_PATH;

const GeneratedFunctions& runtime_header() {
    static const GeneratedFunctions f = [] {
        GeneratedFunctions g = EOMGEN_CHECK_FUNCTIONS(eom::check_runtime);
        g.in_double = in_double;
        g.in_float = in_float;
        g.in_interval = in_interval;
        g.in_autodiff = in_autodiff;
        return g;
    }();
    return f;
}

const GeneratedFunctions& baked_header() {
    static const GeneratedFunctions f = EOMGEN_CHECK_FUNCTIONS(eom::check_baked);
    return f;
}

}  // namespace eomgen::test
