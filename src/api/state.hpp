// What an eomgen::api::LoadedModel and Result hold (include/eomgen/result.hpp): the
// loaded model, its derivation and what the options asked for besides, the plans the
// outputs share (made on first need), and the translation of the engine's exceptions
// into eomgen::api::Error at the API's boundary.
#pragma once

#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/linearize.hpp"
#include "dynamics/method_agreement.hpp"
#include "emitters/cpp_emitter.hpp"
#include "eomgen/options.hpp"
#include "eomgen/result.hpp"
#include "model/model.hpp"
#include "model/model_loader.hpp"
#include "planning/code_plan.hpp"
#include "planning/document_plan.hpp"
#include "planning/regressor_plan.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen::api {

struct LoadedModel::State {
    Model model;
    std::string path;  // "" for the built-in model
    double load_seconds = 0;
};

struct Result::State {
    Model model;
    std::string path;
    double load_seconds = 0;
    Dynamics dynamics;
    std::optional<Agreement> agreement;  // Method::Both
    std::string agreement_text;
    std::optional<RegressorResult> regressor;  // Options::regressor
    double regressor_seconds = 0, adaptive_seconds = 0;
    std::optional<Linearization> linearization;  // Options::linearize
    bool adaptive = false;

    /// The plan of the generated programs for `options` and the C++ header printed
    /// from it, shared by the code outputs (the last options asked for).
    struct Code {
        std::vector<std::string> bake;
        std::string namespace_name;
        CodePlan plan;
        CppCode cpp;
    };
    const Code& code(const CppOptions& options) const;
    const DocumentPlan& document() const;
    const std::string& latex() const;

private:
    mutable std::unique_ptr<Code> code_;
    mutable std::optional<DocumentPlan> document_;
    mutable std::optional<std::string> latex_;
};

/// f() with every std::exception it throws turned into an Error with the same what()
/// (located for a ModelError; an expansion past the limit becomes one at the model
/// file `path`, "" for the built-in model); std::bad_alloc passes through.
template <class F>
auto rethrow_as_api_error(const std::string& path, F&& f) -> decltype(f()) {
    try {
        return std::forward<F>(f)();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const ExpressionTooLarge& e) {
        throw Error(expansion_error_at(path, e).what(), true);
    } catch (const ModelError& e) {
        throw Error(e.what(), true);
    } catch (const std::exception& e) {
        throw Error(e.what());
    }
}

}  // namespace eomgen::api
