#include "planning/regressor_plan.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {

using GiNaC::ex;

RegressorPlan plan_regressor(const Model& model, const std::string& prefix, const std::set<std::string>& taken,
                             const RegressorResult* derived, bool adaptive) {
    auto program = [&](const std::vector<ex>& outputs) {
        return prepare_for_code(eliminate_common_subexpressions(outputs, "_r"), prefix, taken);
    };
    const Regressor r = derived ? derived->regressor : standard_regressor(model);
    RegressorPlan plan;
    for (const auto& s : r.standard) plan.standard_names.push_back(s.name);
    plan.standard_values = program(standard_values(r));
    // Derivations of Y, the cheapest kept (the first of equal cost): the recursion as a
    // program (each quantity a temporary) in each order of projection, also with its
    // repeated products shared, and the common subexpressions of the plain expressions
    // (the inward order's: on the shipped models the outward order's plain
    // expressions, and sharing the products of a CSE program, never came out cheaper).
    struct Derivation {
        std::string formulation;
        Program kept;
        const ExMatrix* plain;  // or nullptr
    };
    auto cheapest = [&](const std::vector<Derivation>& derivations, const std::vector<size_t>& columns,
                        std::string& formulation) {
        const size_t cols = r.standard.size();
        std::optional<Program> best;
        long best_cost = 0;
        auto consider = [&](Program p, const std::string& name) {
            const long cost = total_operations(count_operations(p));
            if (!best || cost < best_cost) {
                best = std::move(p);
                best_cost = cost;
                formulation = name;
            }
        };
        const size_t rows = static_cast<size_t>(model.dof());
        for (const Derivation& d : derivations) {
            Program subset = d.kept;
            subset.outputs.clear();
            for (size_t i = 0; i < rows; ++i)
                for (size_t c : columns) subset.outputs.push_back(d.kept.outputs[i * cols + c]);
            const Program code = prepare_for_code(subset, prefix, taken);
            consider(code, d.formulation);
            consider(prepare_for_code(share_repeated_products(code, "_p"), prefix, taken),
                     d.formulation + ", repeated products shared");
            if (!d.plain) continue;
            std::vector<ex> plain;
            for (size_t i = 0; i < rows; ++i)
                for (size_t c : columns) plain.push_back((*d.plain)[i][c]);
            consider(program(plain), d.formulation + ", common subexpressions");
        }
        return *best;
    };
    const std::string linear = "linear form of the Newton-Euler recursion";
    const std::string carried = ", wrenches carried to each joint", projected = ", joint axes projected into each link";
    std::vector<Derivation> derivations;
    derivations.push_back({linear + carried, standard_regressor_program(model, RegressorForm::CarriedWrenches), &r.Y});
    derivations.push_back({linear + projected, standard_regressor_program(model, RegressorForm::ProjectedAxes), nullptr});
    std::vector<size_t> all_columns(r.standard.size());
    for (size_t c = 0; c < all_columns.size(); ++c) all_columns[c] = c;
    plan.Y = cheapest(derivations, all_columns, plan.Y_formulation);
    BaseParameters b;
    try {
        b = derived ? derived->base : base_parameters(model, r);
    } catch (const BaseParameterError& e) {
        plan.base_unavailable = e.what();
        return plan;
    }
    plan.has_base = true;
    CanonicalOrder order;
    GinacSyntax str(order);
    for (const auto& e : b.parameters) plan.base_expressions.push_back(str(e));
    for (const auto& e : b.assumptions) plan.assumptions.push_back(str(e));
    plan.base_exact = b.exact;
    plan.base_values = program(base_values(r, b));
    const std::vector<size_t> independent(b.independent.begin(), b.independent.end());
    plan.Y_base = cheapest(derivations, independent, plan.Y_base_formulation);
    if (adaptive) {
        const AdaptiveRegressor a = derived && derived->adaptive ? *derived->adaptive : adaptive_regressor(model, r);
        plan.has_adaptive = true;
        plan.qd_r = a.qd_r;
        plan.qdd_r = a.qdd_r;
        const std::string polarized = linear + ", velocity products polarized";
        std::vector<Derivation> forms;
        forms.push_back({polarized + carried, adaptive_regressor_program(model, r, a, RegressorForm::CarriedWrenches), &a.Y});
        forms.push_back({polarized + projected, adaptive_regressor_program(model, r, a, RegressorForm::ProjectedAxes), nullptr});
        plan.Y_adaptive = cheapest(forms, all_columns, plan.Y_adaptive_formulation);
        plan.Y_base_adaptive = cheapest(forms, independent, plan.Y_base_adaptive_formulation);
    }
    return plan;
}

}  // namespace eomgen
