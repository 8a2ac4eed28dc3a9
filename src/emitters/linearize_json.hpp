// The "linearization" object of `eomgen derive --linearize --json FILE`
// (docs/json-format.md, "Linearization"): the equilibrium, M0, K, D0, the exact
// ω² where known, the mode shapes, the state-space A and B, as expressions, and
// the same at the parameters' defaults as numbers under "values".
#pragma once

#include <nlohmann/json.hpp>

#include "dynamics/linearize.hpp"
#include "simplification/ginac_syntax.hpp"

namespace eomgen {

nlohmann::ordered_json linearization_json(const Linearization& lin, GinacSyntax& str);

}  // namespace eomgen
