// The regressor's part of `eomgen derive --regressor`'s summary and of --stats.
#pragma once

#include <string>

#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"

namespace eomgen {

/// "Regressor: tau = Y pi, N standard parameters, B base parameters:" then one line
/// per base parameter (its expression in the standard names), the genericity
/// assumptions where there are any.
/// With `adaptive` (--adaptive), then its defining equation and the names of the
/// reference velocities and accelerations.
std::string regressor_summary(const Model& model, const Regressor& r, const BaseParameters& b,
                              const AdaptiveRegressor* adaptive = nullptr);

/// Operation counts of Y and Y_base as straight-line programs (shared subexpressions),
/// and the time taken; with `adaptive`, those of Y_r and Y_r,base and the time they took.
std::string regressor_stats_text(const Model& model, const Regressor& r, const BaseParameters& b, double seconds,
                                 const AdaptiveRegressor* adaptive = nullptr, double adaptive_seconds = 0);

}  // namespace eomgen
