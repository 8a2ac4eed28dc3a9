// The regressor's part of `eomgen derive --regressor`'s summary and of --stats.
#pragma once

#include <string>

#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"

namespace eomgen {

/// "Regressor: tau = Y pi, N standard parameters, B base parameters:" then one line
/// per base parameter (its expression in the standard names), the genericity
/// assumptions where there are any.
std::string regressor_summary(const Model& model, const Regressor& r, const BaseParameters& b);

/// Operation counts of Y and Y_base as straight-line programs (shared subexpressions),
/// and the time taken.
std::string regressor_stats_text(const Model& model, const Regressor& r, const BaseParameters& b, double seconds);

}  // namespace eomgen
