// Numeric evaluation of a symbolic Dynamics result at the model's parameter
// defaults, for comparing it with the independent references.
#pragma once

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "support/compare.hpp"  // close()
#include "simplification/evaluator.hpp"

namespace eomgen::test {

class DynamicsEvaluator {
public:
    DynamicsEvaluator(const Model& model, const Dynamics& d);

    struct Values {
        Eigen::MatrixXd M, C;
        Eigen::VectorXd H, G, D, tau;
        double T = 0, V = 0;
    };
    Values operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const;

private:
    int n_;
    std::unique_ptr<Evaluator> eval_;
};

/// Uniform random state in [-lo, hi] per component, deterministic for the engine.
Eigen::VectorXd random_vector(std::mt19937& rng, int n, double range);

}  // namespace eomgen::test
