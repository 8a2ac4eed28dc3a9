// What the commands that read a model (derive, check, simulate, identify) share:
// the options of how it is read (--allow-inconsistent-inertia, --strict-inertia,
// --lock, --lock-subtree) and the printing of the model's warnings.
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>

#include "model/model.hpp"

namespace eomgen {

/// Registers those options on `sub`, setting `options`.
void add_model_options(CLI::App* sub, ModelOptions& options);

/// Prints each of the model's warnings as `FILE:LINE:COL: warning: MESSAGE`, one a
/// line, on `out` (the commands use stderr, right after loading the model).
void print_warnings(const Model& model, std::ostream& out);

}  // namespace eomgen
