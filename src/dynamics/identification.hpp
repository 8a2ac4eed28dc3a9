// Least-squares identification of the base parameters (eomgen identify,
// docs/identification.md): at every sample k the base regressor Y_base(q_k, qd_k,
// qdd_k) is evaluated numerically (the model's other parameters — lengths, g, ... —
// at given values), the rows are stacked, each joint's rows scaled by its weight w_i,
//   A = [W Y_base(x_1); W Y_base(x_2); ...],   b = [W tau_1; W tau_2; ...],
// and pi_base = argmin |A pi − b| is solved by an SVD of A with its columns scaled to
// unit norm. Standard deviations from the covariance sigma² (AᵀA)⁻¹ with
// sigma² = |A pi − b|² / (rows − n_base).
// Weights: given per joint, or (reweight) a first pass with the given weights and a
// second with each joint's rows scaled by the inverse RMS of its first-pass residual,
// so that joints with noisier torques count less (weighted least squares with the
// joints' noise levels estimated from the data).
// The data must excite every base parameter: when the scaled stacked regressor's
// numerical rank (singular values above 1e-9 of the largest) is below n_base, the
// parameters that take part in the undetermined combinations (a component above 1e-6
// in the null space) are reported by NotIdentifiable.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <stdexcept>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/measurements.hpp"
#include "model/model.hpp"
#include "simplification/evaluator.hpp"

namespace eomgen {

struct IdentificationOptions {
    std::vector<double> joint_weights;  // one per joint, > 0; empty: all 1
    bool reweight = false;              // second pass weighted by the inverse residual RMS per joint
};

struct Identification {
    Eigen::VectorXd estimate, std;       // per base parameter
    double condition_number = 0;         // of the stacked (weighted) regressor A
    double scaled_condition_number = 0;  // of A with unit-norm columns
    double residual_rms = 0;             // of tau − Y_base pi over every row, unweighted
    Eigen::VectorXd joint_residual_rms;  // the same per joint
    Eigen::VectorXd joint_weights;       // the weights used (of the last pass)
    double sigma = 0;                    // sqrt(|A pi − b|² / (rows − n_base)), in weighted units
    int samples = 0, rows = 0;
};

/// The data leave some base parameters undetermined.
class NotIdentifiable : public std::runtime_error {
public:
    NotIdentifiable(int rank, std::vector<int> parameters)
        : std::runtime_error("the data do not determine every base parameter"),
          rank(rank),
          parameters(std::move(parameters)) {}
    int rank;                     // numerical rank of the stacked regressor
    std::vector<int> parameters;  // indices into BaseParameters::parameters
};

/// Evaluates Y_base at samples; `parameter_values` holds a value for each of
/// model.parameters (those Y_base does not use are ignored).
class BaseRegressorEvaluator {
public:
    BaseRegressorEvaluator(const Model& model, const BaseParameters& b, const std::vector<double>& parameter_values);
    /// dof × n_base at one state.
    Eigen::MatrixXd operator()(const double* q, const double* qd, const double* qdd) const;

private:
    int n_, nb_;
    std::unique_ptr<Evaluator> eval_;
};

/// Throws NotIdentifiable, or std::invalid_argument for too few samples or bad weights.
Identification identify(const BaseRegressorEvaluator& Y, const Measurements& data,
                        const IdentificationOptions& options = {});

}  // namespace eomgen
