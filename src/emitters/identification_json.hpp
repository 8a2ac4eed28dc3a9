// `eomgen identify --json`: the estimated base parameters (expression, estimate,
// standard deviation), the fit's condition numbers and residuals, and the joints'
// weights and residuals (docs/identification.md).
#pragma once

#include <string>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/identification.hpp"
#include "dynamics/measurements.hpp"

namespace eomgen {

/// The JSON text (two-space indented, a final newline); `coordinates` name the joints.
std::string identification_json(const BaseParameters& b, const Identification& id, const Measurements& data,
                                const std::vector<std::string>& coordinates);

}  // namespace eomgen
