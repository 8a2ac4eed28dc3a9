// What `eomgen identify` prints: one line per base parameter (its expression, the
// estimate, the standard deviation and the relative one), the condition numbers, the
// residual RMS per joint and the sample count (docs/identification.md); or, when the
// data leave base parameters undetermined, which ones and what to do about it.
#pragma once

#include <string>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/identification.hpp"
#include "dynamics/measurements.hpp"

namespace eomgen {

/// The summary of an estimate from the data file `data_label`; `coordinates` name
/// the joints, and `weighted` shows each joint's weight beside its residual.
std::string identification_summary(const std::string& model_name, const BaseParameters& b, const Identification& id,
                                   const Measurements& data, const std::string& data_label,
                                   const std::vector<std::string>& coordinates, bool weighted);

/// Why `data_label` identifies no estimate: the rank and the undetermined parameters.
std::string not_identifiable_text(const std::string& model_name, const BaseParameters& b, const NotIdentifiable& e,
                                  const std::string& data_label);

}  // namespace eomgen
