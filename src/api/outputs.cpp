// The emitters behind include/eomgen/outputs.hpp, called as `eomgen derive` calls
// them for each output (src/cli/derive_command.cpp).
#include "eomgen/outputs.hpp"

#include "api/state.hpp"
#include "dynamics/link_energy.hpp"
#include "emitters/c_emitter.hpp"
#include "emitters/cpp_emitter.hpp"
#include "emitters/derivation_stats.hpp"
#include "emitters/html.hpp"
#include "emitters/json.hpp"
#include "emitters/latex.hpp"
#include "emitters/linearize_summary.hpp"
#include "emitters/matlab_emitter.hpp"
#include "emitters/pdf.hpp"
#include "emitters/python_emitter.hpp"
#include "emitters/regressor_summary.hpp"
#include "emitters/summary.hpp"
#include "model/bake.hpp"
#include "model/cpp_names.hpp"

namespace eomgen::api {

const Result::State::Code& Result::State::code(const CppOptions& options) const {
    if (code_ && code_->bake == options.bake && code_->namespace_name == options.namespace_name) return *code_;
    if (!options.namespace_name.empty())
        if (const std::string problem = namespace_problem(options.namespace_name); !problem.empty()) throw Error(problem);
    CodeOptions code;
    code.bake = resolve_bake_names(model, options.bake);
    code.namespace_name = options.namespace_name;
    code.regressor = regressor.has_value();
    code.regressor_derived = regressor ? &*regressor : nullptr;
    code.adaptive = adaptive;
    CodePlan plan = plan_code(model, dynamics, code);
    CppCode cpp = emit_cpp(plan);
    code_ = std::make_unique<Code>(Code{options.bake, options.namespace_name, std::move(plan), std::move(cpp)});
    return *code_;
}

const DocumentPlan& Result::State::document() const {
    if (!document_) document_ = plan_document(model, dynamics, regressor ? &*regressor : nullptr);
    return *document_;
}

const std::string& Result::State::latex() const {
    if (!latex_) latex_ = emit_latex(model, dynamics, document(), linearization ? &*linearization : nullptr);
    return *latex_;
}

namespace {

// f(state), with the engine's exceptions as Errors.
template <class F>
std::string emitted(const Result& result, F&& f) {
    const Result::State& s = result.state();
    return rethrow_as_api_error(s.path, [&] { return f(s); });
}

}  // namespace

std::string cpp_header(const Result& result, const CppOptions& options) {
    return emitted(result, [&](const Result::State& s) { return s.code(options).cpp.text; });
}

std::string c_header(const Result& result, const CppOptions& options) {
    return emitted(result, [&](const Result::State& s) { return emit_c(s.code(options).plan); });
}

std::string python_module(const Result& result, const CppOptions& options) {
    return emitted(result, [&](const Result::State& s) { return emit_python(s.code(options).plan); });
}

std::string matlab_file(const Result& result, const std::string& function_name, const CppOptions& options) {
    return emitted(result, [&](const Result::State& s) {
        std::string name = function_name;
        if (name.empty()) name = matlab_function_name_problem(s.model.name).empty() ? s.model.name : "eom_" + s.model.name;
        if (const std::string problem = matlab_function_name_problem(name); !problem.empty()) throw Error(problem);
        return emit_matlab(s.code(options).plan, name);
    });
}

std::string json(const Result& result) {
    return emitted(result, [&](const Result::State& s) {
        JsonOptions options;
        options.linearization = s.linearization ? &*s.linearization : nullptr;
        options.regressor = s.regressor ? &s.regressor->regressor : nullptr;
        options.base = s.regressor ? &s.regressor->base : nullptr;
        options.adaptive = s.regressor && s.regressor->adaptive ? &*s.regressor->adaptive : nullptr;
        return emit_json(s.model, s.dynamics, options);
    });
}

std::string latex(const Result& result) {
    return emitted(result, [&](const Result::State& s) { return s.latex(); });
}

std::string pdf(const Result& result) {
    return emitted(result, [&](const Result::State& s) { return model_pdf(s.model, s.latex()); });
}

std::string html(const Result& result) {
    return emitted(result, [&](const Result::State& s) {
        return emit_html(s.model, s.dynamics, s.document(), s.linearization ? &*s.linearization : nullptr);
    });
}

std::string summary(const Result& result) {
    return emitted(result, [&](const Result::State& s) {
        std::string text = emit_summary(s.model, s.dynamics);
        if (s.linearization) text += emit_linearize_summary(s.model, *s.linearization);
        if (s.regressor)
            text += regressor_summary(s.model, s.regressor->regressor, s.regressor->base,
                                      s.regressor->adaptive ? &*s.regressor->adaptive : nullptr);
        return text;
    });
}

std::string agreement(const Result& result) { return result.state().agreement_text; }

std::string stats(const Result& result, const CppOptions& options) {
    return emitted(result, [&](const Result::State& s) {
        std::string text = derivation_stats_text(s.model, s.dynamics, s.load_seconds);
        text += cpp_stats_text(s.code(options).cpp);
        if (s.regressor)
            text += regressor_stats_text(s.model, s.regressor->regressor, s.regressor->base, s.regressor_seconds,
                                         s.regressor->adaptive ? &*s.regressor->adaptive : nullptr, s.adaptive_seconds);
        return text;
    });
}

}  // namespace eomgen::api
