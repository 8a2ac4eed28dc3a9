// The readable summary `eomgen derive` prints on stdout: M, H, G (and D) in the
// lecture's notation, with the abbreviations it used.
#pragma once

#include <string>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

std::string emit_summary(const Model& model, const Dynamics& d);

}  // namespace eomgen
