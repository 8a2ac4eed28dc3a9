#include "planning/regressor_plan.hpp"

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
    // Two derivations of Y, the cheaper kept: the recursion as a program (each
    // quantity a temporary), and the common subexpressions of its plain expressions.
    const Program kept = standard_regressor_program(model);
    auto cheaper = [&](const std::vector<size_t>& columns) {
        const size_t cols = r.standard.size();
        Program subset = kept;
        subset.outputs.clear();
        std::vector<ex> plain;
        for (size_t i = 0; i < r.Y.size(); ++i)
            for (size_t c : columns) {
                subset.outputs.push_back(kept.outputs[i * cols + c]);
                plain.push_back(r.Y[i][c]);
            }
        Program a = prepare_for_code(subset, prefix, taken), b = program(plain);
        return total_operations(count_operations(b)) < total_operations(count_operations(a)) ? b : a;
    };
    std::vector<size_t> all_columns(r.standard.size());
    for (size_t c = 0; c < all_columns.size(); ++c) all_columns[c] = c;
    plan.Y = cheaper(all_columns);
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
    plan.Y_base = cheaper(std::vector<size_t>(b.independent.begin(), b.independent.end()));
    if (adaptive) {
        const AdaptiveRegressor a = derived && derived->adaptive ? *derived->adaptive : adaptive_regressor(model, r);
        plan.has_adaptive = true;
        plan.qd_r = a.qd_r;
        plan.qdd_r = a.qdd_r;
        std::vector<ex> all, base;
        for (const auto& row : a.Y) all.insert(all.end(), row.begin(), row.end());
        for (const auto& row : adaptive_base_regressor(a, b)) base.insert(base.end(), row.begin(), row.end());
        plan.Y_adaptive = program(all);
        plan.Y_base_adaptive = program(base);
    }
    return plan;
}

}  // namespace eomgen
