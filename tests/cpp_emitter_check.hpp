// The functions of one generated header (docs/generated-api.md) behind plain
// function pointers over dynamic-size Eigen vectors, so that the checks of
// cpp_emitter_check.cpp are compiled once and linked into every model's checker,
// whose own unit (cpp_emitter_check_model.cpp) only includes the model's two
// generated headers and fills these in.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace eomgen::test {

struct GeneratedFunctions {
    int dof = 0;
    /// sizeof(Parameters): one double per parameter, model order (1 when none).
    std::size_t parameter_bytes = 0;
    /// Whether the double overloads run the header's AVX2 and FMA variant of the
    /// templates here (chosen at run time; see the header's EOMGEN_FASTEST).
    bool dispatches_to_avx2 = false;
    /// Parameters{} as doubles: the defaults the header was generated with.
    std::vector<double> defaults;
    // `p` points to the parameters as doubles (nullptr: none).
    Eigen::MatrixXd (*mass_matrix)(const Eigen::VectorXd& q, const double* p) = nullptr;
    Eigen::VectorXd (*bias)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const double* p) = nullptr;
    Eigen::VectorXd (*gravity)(const Eigen::VectorXd& q, const double* p) = nullptr;
    Eigen::MatrixXd (*coriolis)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const double* p) = nullptr;
    Eigen::VectorXd (*inverse_dynamics)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd, const double* p) = nullptr;
    Eigen::VectorXd (*forward_dynamics)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& tau, const double* p) = nullptr;
    double (*kinetic_energy)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const double* p) = nullptr;
    double (*potential_energy)(const Eigen::VectorXd& q, const double* p) = nullptr;
    void (*inverse_dynamics_derivatives)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                         const double* p, Eigen::MatrixXd& dtau_dq, Eigen::MatrixXd& dtau_dqd) = nullptr;
    void (*forward_dynamics_derivatives)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                         const double* p, Eigen::MatrixXd& dqdd_dq, Eigen::MatrixXd& dqdd_dqd,
                                         Eigen::MatrixXd& dqdd_dtau) = nullptr;
    // Kinematics: frames are the links (file order), then the model's extra frames.
    int n_links = 0;
    std::vector<std::string> frame_names;
    Eigen::Matrix4d (*frame_pose)(int frame, const Eigen::VectorXd& q, const double* p) = nullptr;
    Eigen::MatrixXd (*frame_jacobian)(int frame, const Eigen::VectorXd& q, const double* p) = nullptr;
    Eigen::VectorXd (*frame_jacobian_dot_qd)(int frame, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                             const double* p) = nullptr;
    /// Every frame at once (frame_poses, frame_jacobians): entry k for frame k.
    std::vector<Eigen::Matrix4d> (*frame_poses)(const Eigen::VectorXd& q, const double* p) = nullptr;
    std::vector<Eigen::MatrixXd> (*frame_jacobians)(const Eigen::VectorXd& q, const double* p) = nullptr;
    Eigen::Vector3d (*center_of_mass)(const Eigen::VectorXd& q, const double* p) = nullptr;
    /// inverse_dynamics with external wrenches (6 × n_links).
    Eigen::VectorXd (*inverse_dynamics_wrenches)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd, const Eigen::MatrixXd& f_ext,
                                                 const double* p) = nullptr;

    // The regressor (both headers are generated with --regressor).
    std::vector<std::string> standard_parameter_names;
    std::vector<std::string> base_parameter_expressions;  // n_base entries
    Eigen::VectorXd (*standard_parameters)(const double* p) = nullptr;
    Eigen::MatrixXd (*regressor)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                 const double* p) = nullptr;
    Eigen::VectorXd (*base_parameters)(const double* p) = nullptr;
    Eigen::MatrixXd (*base_regressor)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const double* p) = nullptr;
    // The adaptive-control form (--adaptive): (q, qd, qd_r, qdd_r, p).
    Eigen::MatrixXd (*adaptive_regressor)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qd_r,
                                          const Eigen::VectorXd& qdd_r, const double* p) = nullptr;
    Eigen::MatrixXd (*adaptive_base_regressor)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qd_r, const Eigen::VectorXd& qdd_r,
                                               const double* p) = nullptr;

    // The function templates in other scalar types, at the default parameters
    // (ParametersT<Scalar>{}), runtime header only. Every function's outputs at one
    // state in one vector, laid out as outputs_layout says.
    using Outputs = Eigen::MatrixXd (*)(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau);
    Outputs in_double = nullptr;    // one column
    Outputs in_float = nullptr;     // one column, converted to double
    Outputs in_interval = nullptr;  // columns: lower and upper bounds (support/interval_scalar.hpp)
    /// Eigen::AutoDiffScalar<VectorXd> seeded on q and qd: column 0 the values,
    /// 1 + k the derivatives by q[k], 1 + dof + k those by qd[k].
    Outputs in_autodiff = nullptr;
};

/// Where each function's outputs are in the vectors of GeneratedFunctions::Outputs.
struct OutputsLayout {
    int n;
    int frames = 0;  // n_frames
    int links = 0;   // n_links
    int M() const { return 0; }            // n*n, by columns
    int C() const { return n * n; }        // n*n, by columns
    int H() const { return 2 * n * n; }    // n
    int G() const { return H() + n; }      // n
    int tau() const { return G() + n; }    // inverse_dynamics(q, qd, qdd)
    int qdd() const { return tau() + n; }  // forward_dynamics(q, qd, tau)
    int T() const { return qdd() + n; }
    int V() const { return T() + 1; }
    // The derivative functions' matrices, n*n each, by columns.
    int dtau_dq() const { return V() + 1; }
    int dtau_dqd() const { return dtau_dq() + n * n; }
    int dqdd_dq() const { return dtau_dqd() + n * n; }
    int dqdd_dqd() const { return dqdd_dq() + n * n; }
    int dqdd_dtau() const { return dqdd_dqd() + n * n; }
    // The kinematics.
    int poses() const { return dqdd_dtau() + n * n; }          // 16 per frame, by columns
    int jacobians() const { return poses() + 16 * frames; }    // 6 n per frame, by columns
    int jdot_qd() const { return jacobians() + 6 * n * frames; }  // 6 per frame
    int com() const { return jdot_qd() + 6 * frames; }         // 3
    int tau_wrenches() const { return com() + 3; }             // n: inverse_dynamics with test_wrench
    int all_poses() const { return tau_wrenches() + n; }       // frame_poses: as poses()
    int all_jacobians() const { return all_poses() + 16 * frames; }  // frame_jacobians: as jacobians()
    int size() const { return all_jacobians() + 6 * n * frames; }
};

/// The external wrench on link k used by the Outputs vectors: entry r is 0.3 (r + 1) - 0.7 k.
inline double test_wrench(int r, int k) { return 0.3 * (r + 1) - 0.7 * k; }

/// The runtime header's templates in other scalar types (cpp_emitter_check_scalars.cpp).
Eigen::MatrixXd scalar_outputs_double(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const Eigen::VectorXd& tau);
Eigen::MatrixXd scalar_outputs_float(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                     const Eigen::VectorXd& tau);
Eigen::MatrixXd scalar_outputs_interval(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau);
Eigen::MatrixXd scalar_outputs_autodiff(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau);

/// Defined by the model's own unit: the header with runtime parameters, the one with
/// every parameter baked, and the model file they were generated from.
const GeneratedFunctions& runtime_header();
const GeneratedFunctions& baked_header();
extern const char* const kModelPath;

}  // namespace eomgen::test
