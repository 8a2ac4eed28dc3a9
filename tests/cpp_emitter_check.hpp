// The functions of one generated header (docs/generated-api.md) behind plain
// function pointers over dynamic-size Eigen vectors, so that the checks of
// cpp_emitter_check.cpp are compiled once and linked into every model's checker,
// whose own unit (cpp_emitter_check_model.cpp) only includes the model's two
// generated headers and fills these in.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace eomgen::test {

struct GeneratedFunctions {
    int dof = 0;
    /// sizeof(Parameters): one double per parameter, model order (1 when none).
    std::size_t parameter_bytes = 0;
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
    int M() const { return 0; }            // n*n, by columns
    int C() const { return n * n; }        // n*n, by columns
    int H() const { return 2 * n * n; }    // n
    int G() const { return H() + n; }      // n
    int tau() const { return G() + n; }    // inverse_dynamics(q, qd, qdd)
    int qdd() const { return tau() + n; }  // forward_dynamics(q, qd, tau)
    int T() const { return qdd() + n; }
    int V() const { return T() + 1; }
    int size() const { return V() + 1; }
};

/// Defined by the model's own unit: the header with runtime parameters, the one with
/// every parameter baked, and the model file they were generated from.
const GeneratedFunctions& runtime_header();
const GeneratedFunctions& baked_header();
extern const char* const kModelPath;

}  // namespace eomgen::test
