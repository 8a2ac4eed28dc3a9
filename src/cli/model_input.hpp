// What the commands that read a model (derive, check, simulate, identify) share:
// the options of how it is read (--allow-inconsistent-inertia, --strict-inertia,
// --lock, --lock-subtree), the printing of the model's warnings, and where an
// error about the work on a model points.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <string>

#include "eomgen/options.hpp"
#include "model/model.hpp"

namespace eomgen {

/// Registers those options on `sub`, setting `options`.
void add_model_options(CLI::App* sub, ModelOptions& options);

/// The library's options (include/eomgen/options.hpp) with those model choices set.
api::Options api_model_options(const ModelOptions& options);

/// run(), with an expansion past the limit (simplification/expansion_budget.hpp)
/// reported as an error at the model file `model_path` ("" for the built-in model):
/// `FILE: error: STAGE: expanding one expression would give up to N terms ...`.
int run_located(const std::string& model_path, const std::function<int()>& run);

/// Prints each of the model's warnings as `FILE:LINE:COL: warning: MESSAGE`, one a
/// line, on `out` (the commands use stderr, right after loading the model).
void print_warnings(const Model& model, std::ostream& out);

}  // namespace eomgen
