#include "cli/model_input.hpp"

#include <ostream>

#include "model/model_loader.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

void add_model_options(CLI::App* sub, ModelOptions& options) {
    sub->add_flag("--allow-inconsistent-inertia", options.allow_inconsistent_inertia,
                  "Accept inertia tensors that are not positive semi-definite or break the triangle inequality "
                  "(at the parameters' defaults) with a warning instead of an error, and use them as given "
                  "(YAML models can say so themselves: allow_inconsistent_inertia: true)");
    sub->add_flag("--strict-inertia", options.strict_inertia,
                  "URDF models: refuse an inertia tensor that breaks the triangle inequality (by default a "
                  "published description's is used with a warning, as it still gives a positive definite M)");
    sub->add_option("--lock", options.locks,
                    "Make JOINT fixed at VALUE (default 0; radians or metres, a number or pi/2): it leaves the "
                    "coordinates, and the rest of the model is derived with it in that position. Repeatable; "
                    "JOINT is the model's or the URDF's name")
        ->type_name("JOINT[=VALUE]");
    sub->add_option("--lock-subtree", options.locked_subtrees,
                    "Make the joint of LINK and every joint below it fixed at 0 (drop a gripper, a hand or an arm). "
                    "Repeatable")
        ->type_name("LINK");
}

api::Options api_model_options(const ModelOptions& options) {
    api::Options o;
    o.allow_inconsistent_inertia = options.allow_inconsistent_inertia;
    o.strict_inertia = options.strict_inertia;
    o.locks = options.locks;
    o.locked_subtrees = options.locked_subtrees;
    return o;
}

int run_located(const std::string& model_path, const std::function<int()>& run) {
    try {
        return run();
    } catch (const ExpressionTooLarge& e) {
        throw expansion_error_at(model_path, e);
    }
}

void print_warnings(const Model& model, std::ostream& out) {
    for (const auto& w : model.warnings) out << w.text() << "\n";
}

}  // namespace eomgen
