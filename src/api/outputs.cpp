// The emitters behind include/eomgen/outputs.hpp, called as `eomgen derive` calls
// them for --cpp, --json, --latex and the summary (src/cli/derive_command.cpp).
#include "eomgen/outputs.hpp"

#include "api/state.hpp"
#include "dynamics/link_energy.hpp"
#include "emitters/cpp_emitter.hpp"
#include "emitters/json.hpp"
#include "emitters/latex.hpp"
#include "emitters/summary.hpp"
#include "model/bake.hpp"
#include "model/cpp_names.hpp"

namespace eomgen::api {

std::string cpp_header(const Result& result, const CppOptions& options) {
    return rethrow_as_api_error([&] {
        const Result::State& s = result.state();
        if (!options.namespace_name.empty())
            if (const std::string problem = namespace_problem(options.namespace_name); !problem.empty())
                throw Error(problem);
        const auto bake = resolve_bake_names(s.model, options.bake);
        CodeOptions code;
        code.bake = bake;
        code.namespace_name = options.namespace_name;
        return emit_cpp(plan_code(s.model, s.dynamics, code)).text;
    });
}

std::string json(const Result& result) {
    return rethrow_as_api_error([&] { return emit_json(result.state().model, result.state().dynamics); });
}

std::string latex(const Result& result) {
    return rethrow_as_api_error([&] {
        const Result::State& s = result.state();
        return emit_latex(s.model, s.dynamics, plan_document(s.model, s.dynamics));
    });
}

std::string summary(const Result& result) {
    return rethrow_as_api_error([&] { return emit_summary(result.state().model, result.state().dynamics); });
}

}  // namespace eomgen::api
