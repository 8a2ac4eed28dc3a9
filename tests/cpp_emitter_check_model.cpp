// One model's part of its checker (cpp_emitter_check.cpp): its two generated
// headers, compiled here with -Wall -Wextra -Wpedantic -Werror, behind the function
// pointers of cpp_emitter_check.hpp (the runtime header's templates in other scalar
// types: cpp_emitter_check_scalars.cpp). EOM_MODEL_PATH names the model file.
#include <cstring>
#include <type_traits>

#include "baked.hpp"
#include "cpp_emitter_check.hpp"
#include "runtime.hpp"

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

}  // namespace

// The regressor functions of NS, where the headers have them (--regressor).
#ifdef EOMGEN_CHECK_REGRESSOR
#define EOMGEN_CHECK_REGRESSOR_FUNCTIONS(NS)                                                                \
        f.standard_parameter_names.assign(NS::standard_parameter_names, NS::standard_parameter_names + NS::n_standard); \
        f.base_parameter_expressions.assign(NS::base_parameter_expressions,                                 \
                                            NS::base_parameter_expressions + NS::n_base);                   \
        f.standard_parameters = [](const double* p) -> V { return NS::standard_parameters(parameters<P>(p)); }; \
        f.regressor = [](const V& q, const V& qd, const V& qdd, const double* p) -> Eigen::MatrixXd {       \
            return NS::regressor(q, qd, qdd, parameters<P>(p));                                             \
        };                                                                                                  \
        f.base_parameters = [](const double* p) -> V { return NS::base_parameters(parameters<P>(p)); };     \
        f.base_regressor = [](const V& q, const V& qd, const V& qdd, const double* p) -> Eigen::MatrixXd {  \
            return NS::base_regressor(q, qd, qdd, parameters<P>(p));                                        \
        };                                                                                                  \
        f.adaptive_regressor = [](const V& q, const V& qd, const V& r, const V& rr, const double* p) -> Eigen::MatrixXd { \
            return NS::adaptive_regressor(q, qd, r, rr, parameters<P>(p));                                  \
        };                                                                                                  \
        f.adaptive_base_regressor = [](const V& q, const V& qd, const V& r, const V& rr,                    \
                                       const double* p) -> Eigen::MatrixXd {                                \
            return NS::adaptive_base_regressor(q, qd, r, rr, parameters<P>(p));                             \
        };
#else
#define EOMGEN_CHECK_REGRESSOR_FUNCTIONS(NS)
#endif

// The functions of namespace NS as GeneratedFunctions.
#define EOMGEN_CHECK_FUNCTIONS(NS)                                                                          \
    [] {                                                                                                    \
        using V = Eigen::VectorXd;                                                                          \
        using P = NS::Parameters;                                                                           \
        eomgen::test::GeneratedFunctions f;                                                                 \
        f.dof = NS::dof;                                                                                    \
        f.parameter_bytes = sizeof(P);                                                                      \
        f.dispatches_to_avx2 = NS::detail::dispatches_to_avx2();                                            \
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
        f.inverse_dynamics_derivatives = [](const V& q, const V& qd, const V& qdd, const double* p, Eigen::MatrixXd& a, \
                                            Eigen::MatrixXd& b) {                                           \
            NS::Matrix A, B;                                                                                \
            NS::inverse_dynamics_derivatives(q, qd, qdd, A, B, parameters<P>(p));                           \
            a = A;                                                                                          \
            b = B;                                                                                          \
        };                                                                                                  \
        f.forward_dynamics_derivatives = [](const V& q, const V& qd, const V& tau, const double* p, Eigen::MatrixXd& a, \
                                            Eigen::MatrixXd& b, Eigen::MatrixXd& c) {                       \
            NS::Matrix A, B, C;                                                                             \
            NS::forward_dynamics_derivatives(q, qd, tau, A, B, C, parameters<P>(p));                        \
            a = A;                                                                                          \
            b = B;                                                                                          \
            c = C;                                                                                          \
        };                                                                                                  \
        f.n_links = NS::n_links;                                                                            \
        f.frame_names.assign(NS::frame_names, NS::frame_names + NS::n_frames);                             \
        f.frame_pose = [](int k, const V& q, const double* p) -> Eigen::Matrix4d {                          \
            return NS::frame_pose(k, q, parameters<P>(p));                                                  \
        };                                                                                                  \
        f.frame_jacobian = [](int k, const V& q, const double* p) -> Eigen::MatrixXd {                      \
            return NS::frame_jacobian(k, q, parameters<P>(p));                                              \
        };                                                                                                  \
        f.frame_jacobian_dot_qd = [](int k, const V& q, const V& qd, const double* p) -> V {                \
            return NS::frame_jacobian_dot_qd(k, q, qd, parameters<P>(p));                                   \
        };                                                                                                  \
        f.frame_poses = [](const V& q, const double* p) {                                                   \
            NS::FramePoses X;                                                                               \
            NS::frame_poses(q, X, parameters<P>(p));                                                        \
            return std::vector<Eigen::Matrix4d>(X.begin(), X.end());                                        \
        };                                                                                                  \
        f.frame_jacobians = [](const V& q, const double* p) {                                               \
            NS::FrameJacobians J;                                                                           \
            NS::frame_jacobians(q, J, parameters<P>(p));                                                    \
            return std::vector<Eigen::MatrixXd>(J.begin(), J.end());                                        \
        };                                                                                                  \
        f.center_of_mass = [](const V& q, const double* p) -> Eigen::Vector3d {                             \
            return NS::center_of_mass(q, parameters<P>(p));                                                 \
        };                                                                                                  \
        f.inverse_dynamics_wrenches = [](const V& q, const V& qd, const V& qdd, const Eigen::MatrixXd& w,   \
                                         const double* p) -> V {                                            \
            const NS::Wrenches f_ext = w;                                                                   \
            return NS::inverse_dynamics(q, qd, qdd, f_ext, parameters<P>(p));                               \
        };                                                                                                  \
        EOMGEN_CHECK_REGRESSOR_FUNCTIONS(NS)                                                                \
        return f;                                                                                           \
    }()

namespace eomgen::test {

const char* const kModelPath = EOM_MODEL_PATH;

const GeneratedFunctions& runtime_header() {
    static const GeneratedFunctions f = [] {
        GeneratedFunctions g = EOMGEN_CHECK_FUNCTIONS(eom::check_runtime);
#ifdef EOMGEN_CHECK_SCALARS  // for the models of tests/CMakeLists.txt's EOMGEN_SCALAR_CHECKS
        g.in_double = scalar_outputs_double;
        g.in_float = scalar_outputs_float;
        g.in_interval = scalar_outputs_interval;
        g.in_autodiff = scalar_outputs_autodiff;
#endif
        return g;
    }();
    return f;
}

const GeneratedFunctions& baked_header() {
    static const GeneratedFunctions f = EOMGEN_CHECK_FUNCTIONS(eom::check_baked);
    return f;
}

}  // namespace eomgen::test
