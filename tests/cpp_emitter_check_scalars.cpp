// The runtime header's function templates instantiated with other scalar types,
// for one model's checker (cpp_emitter_check_model.cpp, CppEmitterCheck.
// ScalarTemplatesAgreeWithDouble): float, Boost.Interval (support/interval_scalar.hpp)
// and Eigen::AutoDiffScalar. Compiled with -Wall -Wextra -Wpedantic -Werror at -O0:
// the instantiations with AutoDiffScalar of every function would take minutes to
// optimise.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <type_traits>

#include "cpp_emitter_check.hpp"
#include "runtime.hpp"
#include "support/interval_scalar.hpp"

namespace {

// Every function template of the runtime header instantiated with Scalar, at the
// parameters `p`: the outputs in the layout of OutputsLayout. `lift` turns a double
// input entry (index k of q, qd, qdd, tau: 0, n, 2n, 3n; the external wrenches from 4n)
// into a Scalar.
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
    const eomgen::test::OutputsLayout at{n, ns::n_frames, ns::n_links};
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> out(at.size());
    // Written into `out` directly by the function templates, deduced from the
    // arguments (no explicit <Scalar>).
    const auto put = [&](int first, const ns::MatrixT<Scalar>& A) {
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) out[first + j * n + i] = A(i, j);
    };
    put(at.M(), ns::mass_matrix(qs, p));
    put(at.C(), ns::coriolis(qs, qds, p));
    out.segment(at.H(), n) = ns::bias(qs, qds, p);
    out.segment(at.G(), n) = ns::gravity(qs, p);
    out.segment(at.tau(), n) = ns::inverse_dynamics(qs, qds, qdds, p);
    out.segment(at.qdd(), n) = ns::forward_dynamics(qs, qds, taus, p);
    out[at.T()] = ns::kinetic_energy(qs, qds, p);
    out[at.V()] = ns::potential_energy(qs, p);
    ns::MatrixT<Scalar> A, B, D;
    ns::inverse_dynamics_derivatives(qs, qds, qdds, A, B, p);
    put(at.dtau_dq(), A);
    put(at.dtau_dqd(), B);
    ns::forward_dynamics_derivatives(qs, qds, taus, A, B, D, p);
    put(at.dqdd_dq(), A);
    put(at.dqdd_dqd(), B);
    put(at.dqdd_dtau(), D);
    for (int k = 0; k < ns::n_frames; ++k) {
        const Eigen::Matrix<Scalar, 4, 4> X = ns::frame_pose(k, qs, p);
        const Eigen::Matrix<Scalar, 6, n> J = ns::frame_jacobian(k, qs, p);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) out[at.poses() + 16 * k + 4 * c + r] = X(r, c);
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < 6; ++r) out[at.jacobians() + 6 * n * k + 6 * c + r] = J(r, c);
        out.segment(at.jdot_qd() + 6 * k, 6) = ns::frame_jacobian_dot_qd(k, qs, qds, p);
    }
    ns::FramePosesT<Scalar> all_X;
    ns::FrameJacobiansT<Scalar> all_J;
    ns::frame_poses(qs, all_X, p);
    ns::frame_jacobians(qs, all_J, p);
    for (int k = 0; k < ns::n_frames; ++k) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) out[at.all_poses() + 16 * k + 4 * c + r] = all_X[static_cast<size_t>(k)](r, c);
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < 6; ++r)
                out[at.all_jacobians() + 6 * n * k + 6 * c + r] = all_J[static_cast<size_t>(k)](r, c);
    }
    out.segment(at.com(), 3) = ns::center_of_mass(qs, p);
    ns::WrenchesT<Scalar> f_ext;
    for (int k = 0; k < ns::n_links; ++k)
        for (int r = 0; r < 6; ++r) f_ext(r, k) = lift(eomgen::test::test_wrench(r, k), 4 * n + 6 * k + r);  // a constant
    out.segment(at.tau_wrenches(), n) = ns::inverse_dynamics(qs, qds, qdds, f_ext, p);
    return out;
}

}  // namespace

namespace eomgen::test {

Eigen::MatrixXd scalar_outputs_double(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd& tau) {
    return all_outputs<double>(q, qd, qdd, tau, [](double x, int) { return x; });
}

Eigen::MatrixXd scalar_outputs_float(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                         const Eigen::VectorXd& tau) {
    return all_outputs<float>(q, qd, qdd, tau, [](double x, int) { return static_cast<float>(x); }).cast<double>();
}

Eigen::MatrixXd scalar_outputs_interval(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                            const Eigen::VectorXd& tau) {
    using eomgen::test::Interval;
    const auto out = all_outputs<Interval>(q, qd, qdd, tau, [](double x, int) { return Interval(x); });
    Eigen::MatrixXd bounds(out.size(), 2);
    for (Eigen::Index i = 0; i < out.size(); ++i) bounds.row(i) << out[i].lower(), out[i].upper();
    return bounds;
}

Eigen::MatrixXd scalar_outputs_autodiff(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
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

}  // namespace eomgen::test
