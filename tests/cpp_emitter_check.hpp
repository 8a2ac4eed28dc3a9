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
};

/// Defined by the model's own unit: the header with runtime parameters, the one with
/// every parameter baked, and the model file they were generated from.
const GeneratedFunctions& runtime_header();
const GeneratedFunctions& baked_header();
extern const char* const kModelPath;

}  // namespace eomgen::test
