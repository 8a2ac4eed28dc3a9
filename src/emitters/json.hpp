// The JSON result of `--json` (docs/json-format.md).
// With --method newton-euler, "reactions" lists per link (model order)
// {"joint": coordinate name (the link's name for a fixed joint), "link": name,
//  "force": [x, y, z], "moment": [x, y, z]}: the force and the moment the parent
// exerts on the link, base-frame components, the moment about the link frame's
// origin; like every expression they may use the "subexpressions".
#pragma once

#include <string>

#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/linearize.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"

namespace eomgen {

struct JsonOptions {
    /// Share subexpressions ("subexpressions" key) even for simplified results.
    bool force_subexpressions = false;
    /// --linearize: adds the "linearization" object (emitters/linearize_json.hpp).
    const Linearization* linearization = nullptr;
    /// With both set (--regressor): the "regressor" object, {"subexpressions": [[name,
    /// expr], ...] (its own, used by Y and Y_base only), "standard": [names], "Y": [[expr]],
    /// "base": [expr of the standard names], "Y_base": [[expr]], "assumptions": [expr]}.
    const Regressor* regressor = nullptr;
    const BaseParameters* base = nullptr;
    /// --adaptive (with both above): the regressor object also gets
    /// "reference_velocities" and "reference_accelerations" (the symbols' names),
    /// "Y_adaptive" and "Y_base_adaptive" ([[expr]]); its subexpressions are then
    /// shared by all four matrices.
    const AdaptiveRegressor* adaptive = nullptr;
};

std::string emit_json(const Model& model, const Dynamics& d, const JsonOptions& options = {});

}  // namespace eomgen
