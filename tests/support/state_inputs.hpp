// The inputs of an Evaluator over a model's results: q, q̇, q̈, then every parameter
// (at its default value, 1 without one), and random states in their place.
#pragma once

#include <ginac/ginac.h>

#include <random>
#include <vector>

#include "model/model.hpp"

namespace eomgen::test {

struct Inputs {
    std::vector<GiNaC::symbol> symbols;
    std::vector<double> values;
};

Inputs inputs_of(const Model& m);

/// A random state in place of the first 3n inputs (the same ranges as oracle_test):
/// q in [-pi, pi) (prismatic [-1, 1)), q̇ in [-2, 2), q̈ in [-3, 3) (zero at rest).
void random_state(const Model& m, std::mt19937& e, std::vector<double>& x, bool at_rest = false);

}  // namespace eomgen::test
