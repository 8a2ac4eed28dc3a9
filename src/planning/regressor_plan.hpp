// The code plan of the generated regressor functions (docs/generated-api.md): the
// standard parameters π as functions of the model's parameters, the standard
// regressor Y (τ = Y π), and, where the base-parameter step succeeds, the base
// parameters π_base and their regressor Y_base (τ = Y_base π_base). Each is one
// straight-line program with its common subexpressions shared.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <optional>

#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// A model's regressor and base parameters, as derive --regressor derives them.
struct RegressorResult {
    Regressor regressor;
    BaseParameters base;
    std::optional<AdaptiveRegressor> adaptive;  // with --adaptive
};

struct RegressorPlan {
    std::vector<std::string> standard_names;  // m1, mcx1, ..., as docs/identification.md names them
    Program standard_values;                  // the n_standard values of π, over the parameters
    Program Y;                                // dof × n_standard by rows, over q, qd, qdd and the parameters
    std::string Y_formulation;                // how Y was derived (for the generated code's comment)
    /// Whether the base parameters are available; when not, `base_unavailable` says why
    /// (the base-parameter step's message) and the base fields are empty.
    bool has_base = false;
    std::string base_unavailable;
    std::vector<std::string> base_expressions;  // π_base in the standard names (GiNaC syntax)
    std::vector<std::string> assumptions;       // expressions assumed non-zero (same syntax)
    bool base_exact = true;                     // false: floating-point coefficients
    Program base_values;                        // the n_base values of π_base, over the parameters
    Program Y_base;                             // dof × n_base by rows
    std::string Y_base_formulation;             // how Y_base was derived
    /// With the adaptive-control form (--adaptive): Y_r(q, qd, qd_r, qdd_r) and its
    /// base columns, by rows; the symbols of qd_r and qdd_r (adaptive_regressor.hpp).
    bool has_adaptive = false;
    std::vector<GiNaC::symbol> qd_r, qdd_r;
    Program Y_adaptive, Y_base_adaptive;
    std::string Y_adaptive_formulation, Y_base_adaptive_formulation;
};

/// Plans the regressor functions of `model`; temporaries are named as
/// prepare_for_code names them (`prefix`, avoiding `taken`). `derived`, when given,
/// is the model's regressor and base parameters (the base-parameter step's result)
/// already derived, which is then not derived again.
/// With `adaptive`, the adaptive-control form too.
RegressorPlan plan_regressor(const Model& model, const std::string& prefix, const std::set<std::string>& taken,
                             const RegressorResult* derived = nullptr, bool adaptive = false);

}  // namespace eomgen
