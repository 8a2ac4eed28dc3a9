// The generated Python module (`eomgen derive --python FILE`, docs/generated-python.md):
// the functions of the C++ header (mass_matrix, bias, ...) over NumPy arrays, each
// with an optional `p`, a dict of parameter values (defaults where omitted).
// Each body is the program the code plan chose (planning/code_plan.hpp), the shared
// M inlined.
#pragma once

#include <string>

#include "planning/code_plan.hpp"

namespace eomgen {

std::string emit_python(const CodePlan& plan);

}  // namespace eomgen
