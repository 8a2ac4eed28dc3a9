#include "planning/regressor_plan.hpp"

#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

std::vector<ex> by_rows(const ExMatrix& Y) {
    std::vector<ex> all;
    for (const auto& row : Y) all.insert(all.end(), row.begin(), row.end());
    return all;
}

}  // namespace

RegressorPlan plan_regressor(const Model& model, const std::string& prefix, const std::set<std::string>& taken,
                             const RegressorResult* derived) {
    auto program = [&](const std::vector<ex>& outputs) {
        return prepare_for_code(eliminate_common_subexpressions(outputs, "_r"), prefix, taken);
    };
    const Regressor r = derived ? derived->regressor : standard_regressor(model);
    RegressorPlan plan;
    for (const auto& s : r.standard) plan.standard_names.push_back(s.name);
    plan.standard_values = program(standard_values(r));
    plan.Y = program(by_rows(r.Y));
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
    plan.Y_base = program(by_rows(b.Y_base));
    return plan;
}

}  // namespace eomgen
