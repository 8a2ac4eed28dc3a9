// Reading the lecture's trig abbreviations back into sin/cos: S1 = sin(theta1),
// C12 = cos(theta1 + theta2), C123 = cos(theta1 + theta2 + theta3), as hand-derived
// results write them (eomgen check, docs/expected-file.md) and as the summary prints
// them (emitters/notation.hpp gives the other direction).
//
// Each digit stands for the coordinate whose name ends in that one digit (theta1,
// q1, d1); a coordinate with several (q10) has none. When no coordinate name ends in
// a digit (x, theta), the digits number the coordinates in model order (S2 =
// sin(theta)). When two coordinates end in the same digit, the later one in the
// model counts. A digit may not repeat (C11 is not an abbreviation).
//
// For any coordinate names, S_NAME and C_NAME1_NAME2... are the sine and cosine of
// one coordinate or of a sum of distinct ones (S_phi, C_phi_theta).
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "model/model.hpp"

namespace eomgen {

/// Adds to `table` every abbreviation S<digits>, C<digits>, S_<names> or C_<names>
/// that `text` uses as a word and that stands for sin or cos of a sum of
/// coordinates of `model`. A name
/// already in `table` (a parameter or coordinate of that name) is left as it is,
/// and so is a name that is no abbreviation (C11, or C3 for a 2-dof model), so that
/// parse_expression reports it as an unknown name.
void add_trig_abbreviations(const Model& model, const std::string& text, GiNaC::symtab& table);

}  // namespace eomgen
