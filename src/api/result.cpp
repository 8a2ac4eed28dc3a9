// eomgen::api::load, derive and the accessors (include/eomgen/result.hpp): what
// `eomgen derive MODEL` does before it writes any output (src/cli/derive_command.cpp).
#include "eomgen/result.hpp"

#include <chrono>

#include "api/state.hpp"
#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "dynamics/regressor.hpp"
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

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The regressor, its base parameters and (with `adaptive`) its adaptive form, timed.
void derive_regressor(Result::State& s, bool adaptive) {
    const auto tr = std::chrono::steady_clock::now();
    Regressor r = standard_regressor(s.model);
    BaseParameters b = base_parameters(s.model, r);
    s.regressor = RegressorResult{std::move(r), std::move(b), std::nullopt};
    const auto ta = std::chrono::steady_clock::now();
    s.regressor_seconds = std::chrono::duration<double>(ta - tr).count();
    if (!adaptive) return;
    s.regressor->adaptive = adaptive_regressor(s.model, s.regressor->regressor);
    s.adaptive_seconds = seconds_since(ta);
}

std::vector<std::string> warning_texts(const Model& model) {
    std::vector<std::string> texts;
    for (const auto& w : model.warnings) texts.push_back(w.text());
    return texts;
}

}  // namespace

LoadedModel::LoadedModel(std::shared_ptr<const State> state) : state_(std::move(state)) {}

const std::string& LoadedModel::name() const { return state_->model.name; }

std::vector<std::string> LoadedModel::warnings() const { return warning_texts(state_->model); }

Result::Result(std::shared_ptr<const State> state) : state_(std::move(state)) {}

const std::string& Result::model_name() const { return state_->model.name; }
const std::string& Result::title() const { return state_->model.title; }
int Result::dof() const { return state_->model.dof(); }
const std::string& Result::method() const { return method_name(state_->dynamics.method); }
bool Result::methods_agree() const { return !state_->agreement || state_->agreement->ok(); }

std::vector<std::string> Result::coordinates() const { return state_->model.coordinate_names(); }

std::vector<std::string> Result::warnings() const { return warning_texts(state_->model); }

LoadedModel load(const std::string& model_path, const Options& options) {
    return rethrow_as_api_error(model_path, [&] {
        // Floating-point model data are carried at this precision (as in src/cli/main.cpp).
        GiNaC::Digits = working_digits;
        const auto t0 = std::chrono::steady_clock::now();
        UrdfOptions urdf;
        urdf.root = options.urdf_root;
        urdf.tip = options.urdf_tip;
        ModelOptions model_options;
        model_options.allow_inconsistent_inertia = options.allow_inconsistent_inertia;
        model_options.strict_inertia = options.strict_inertia;
        model_options.locks = options.locks;
        model_options.locked_subtrees = options.locked_subtrees;
        auto state = std::make_shared<LoadedModel::State>();
        state->model = model_path.empty() ? builtin_model() : load_any_model(model_path, urdf, model_options);
        state->path = model_path;
        state->load_seconds = seconds_since(t0);
        return LoadedModel(std::move(state));
    });
}

Result derive(const LoadedModel& loaded, const Options& options) {
    const LoadedModel::State& m = loaded.state();
    return rethrow_as_api_error(m.path, [&] {
        GiNaC::Digits = working_digits;
        auto s = std::make_shared<Result::State>();
        s->model = m.model;
        s->path = m.path;
        s->load_seconds = m.load_seconds;
        s->adaptive = options.regressor && options.adaptive;
        DeriveOptions derive_options;
        derive_options.simplify = simplify_mode(options.simplify);
        s->dynamics = options.method == Method::NewtonEuler ? derive_newton_euler(s->model, derive_options)
                                                            : derive_lagrange(s->model, derive_options);
        if (options.method == Method::Both) {
            const Dynamics ne = derive_newton_euler(s->model, derive_options);
            AgreementOptions ao;
            ao.symbolic = s->model.dof() <= 3 || small_enough_to_simplify(s->model);
            s->agreement = compare_methods(s->model, s->dynamics, ne, ao);
            s->agreement_text = describe(*s->agreement, s->dynamics, ne);
        }
        if (options.regressor) derive_regressor(*s, options.adaptive);
        if (options.linearize)
            s->linearization = linearize(s->model, s->dynamics, parse_operating_point(s->model, options.linearize_at));
        return Result(std::move(s));
    });
}

Result derive(const std::string& model_path, const Options& options) { return derive(load(model_path, options), options); }

const char* version() { return EOMGEN_VERSION; }

}  // namespace eomgen::api
