// The generated MATLAB / GNU Octave file (`eomgen derive --matlab FILE`,
// docs/generated-matlab.md): one function file NAME.m whose main function returns
// a struct of function handles, eom.mass_matrix(q, p), eom.bias(q, qd, p), ...,
// (the functions of the C++ header, as local functions of the file), p an optional
// struct of parameter values (defaults for the fields not given). Each body is the
// program the code plan chose (planning/code_plan.hpp), the shared M inlined.
#pragma once

#include <string>

#include "planning/code_plan.hpp"

namespace eomgen {

/// "" when `name` can name the file's main function (a MATLAB identifier that is
/// not a keyword or a function the file calls); else why not.
std::string matlab_function_name_problem(const std::string& name);

/// The file, its main function named `function_name` (the file's name without .m).
std::string emit_matlab(const CodePlan& plan, const std::string& function_name);

}  // namespace eomgen
