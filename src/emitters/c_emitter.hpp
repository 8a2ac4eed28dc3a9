// The generated C99 header (`eomgen derive --c FILE`, docs/generated-c.md): for
// microcontrollers, without Eigen, heap or global state. One `static inline`
// function per function of the C++ header, NAME_mass_matrix(q, p, M), ...,
// over plain arrays (matrices row-major, dof*dof), a NAME_parameters struct and
// NAME_default_parameters(). Each body is the program the code plan chose
// (planning/code_plan.hpp), the shared M inlined; forward dynamics solves
// M qdd = tau - h by a Cholesky factorisation in place in a fixed-size local array.
#pragma once

#include <string>

#include "planning/code_plan.hpp"

namespace eomgen {

/// The header; its names start with the model's name (NAME_).
std::string emit_c(const CodePlan& plan);

}  // namespace eomgen
