// Checking hand-derived results against the derivation: what `eomgen check MODEL
// EXPECTED` does (docs/expected-file.md, docs/library-api.md).
#pragma once

#include <string>

#include "eomgen/result.hpp"

namespace eomgen::api {

struct CheckOptions {
    /// C passes only as the matrix of the Christoffel symbols of M (`--christoffel`);
    /// otherwise any C whose rows, given whole, satisfy C q_dot = H passes.
    bool christoffel = false;
};

struct CheckReport {
    /// What the program prints: a line per entry, `M[1][1]: ok` or
    /// `M[1][1]: differs by EXPECTED - DERIVED`, then the tally.
    std::string text;
    int entries = 0;  // checked
    int differ = 0;   // of them, not equal
    bool ok() const { return differ == 0; }
};

/// Reads the expected results (`expected_path`, YAML with any of the keys M, C, H,
/// G, D, tau, T, V) and compares them with `model`'s equations of motion (derived by
/// Lagrange, as api::derive's defaults do). Throws Error (a located one for a bad
/// expected file).
CheckReport check(const LoadedModel& model, const std::string& expected_path, const CheckOptions& options = {});

}  // namespace eomgen::api
