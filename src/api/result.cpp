// eomgen::api::derive and the Result accessors (include/eomgen/result.hpp): what
// `eomgen derive MODEL` does before it writes any output (src/cli/derive_command.cpp).
#include "eomgen/result.hpp"

#include "api/state.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model_loader.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen::api {

namespace {

SimplifyMode simplify_mode(Simplify s) {
    switch (s) {
        case Simplify::Always: return SimplifyMode::Always;
        case Simplify::Never: return SimplifyMode::Never;
        case Simplify::Auto: break;
    }
    return SimplifyMode::Auto;
}

}  // namespace

Result::Result(std::shared_ptr<const State> state) : state_(std::move(state)) {}

const std::string& Result::model_name() const { return state_->model.name; }
const std::string& Result::title() const { return state_->model.title; }
int Result::dof() const { return state_->model.dof(); }
const std::string& Result::method() const { return method_name(state_->dynamics.method); }

std::vector<std::string> Result::coordinates() const {
    std::vector<std::string> names;
    for (int i = 0; i < dof(); ++i) names.push_back(state_->model.coordinate(i).name);
    return names;
}

std::vector<std::string> Result::warnings() const {
    std::vector<std::string> texts;
    for (const auto& w : state_->model.warnings) texts.push_back(w.text());
    return texts;
}

Result derive(const std::string& model_path, const Options& options) {
    return rethrow_as_api_error([&] {
        // Floating-point model data are carried at this precision (as in src/cli/main.cpp).
        GiNaC::Digits = working_digits;
        UrdfOptions urdf;
        urdf.root = options.urdf_root;
        urdf.tip = options.urdf_tip;
        ModelOptions model_options;
        model_options.allow_inconsistent_inertia = options.allow_inconsistent_inertia;
        model_options.strict_inertia = options.strict_inertia;
        model_options.locks = options.locks;
        model_options.locked_subtrees = options.locked_subtrees;
        Model model = model_path.empty() ? builtin_model() : load_any_model(model_path, urdf, model_options);
        DeriveOptions derive_options;
        derive_options.simplify = simplify_mode(options.simplify);
        Dynamics d = options.method == Method::NewtonEuler ? derive_newton_euler(model, derive_options)
                                                           : derive_lagrange(model, derive_options);
        return Result(std::make_shared<const Result::State>(Result::State{std::move(model), std::move(d)}));
    });
}

const char* version() { return EOMGEN_VERSION; }

}  // namespace eomgen::api
