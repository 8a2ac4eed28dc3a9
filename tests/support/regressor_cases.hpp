// The models the regressor tests run on (regressor_test, adaptive_regressor_test):
// every shipped model (models/*.yaml), seeded random chains and trees, and CAD-style
// chains (6–8 significant digits, oblique axes, rpy placements, prismatic joints).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen::test {

struct RegressorCase {
    std::string name;
    Model model;
};

std::vector<RegressorCase> regressor_cases();

/// A matrix of expressions by rows, as one vector (for an Evaluator).
std::vector<GiNaC::ex> flatten(const ExMatrix& Y);

}  // namespace eomgen::test
