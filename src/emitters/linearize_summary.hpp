// The small-oscillation section of `eomgen derive --linearize`'s text summary:
// the equilibrium, M0 and K, det(K − ω² M0), the natural frequencies (exact where
// the characteristic polynomial has degree ≤ 2, numeric at the defaults always).
#pragma once

#include <string>

#include "dynamics/linearize.hpp"
#include "model/model.hpp"

namespace eomgen {

std::string emit_linearize_summary(const Model& model, const Linearization& lin);

}  // namespace eomgen
