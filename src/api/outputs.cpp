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
        const Dynamics* lagrange = s.dynamics.method == eomgen::Method::Lagrange ? &s.dynamics : nullptr;
        return emit_cpp(derive_cpp_inputs(s.model, bake, lagrange, options.namespace_name)).text;
    });
}

std::string json(const Result& result) {
    return rethrow_as_api_error([&] { return emit_json(result.state().model, result.state().dynamics); });
}

std::string latex(const Result& result) {
    return rethrow_as_api_error([&] {
        const Result::State& s = result.state();
        const std::vector<LinkEnergy> links =
            latex_shows_steps(s.model, s.dynamics) ? link_energies(s.model) : std::vector<LinkEnergy>{};
        return emit_latex(s.model, s.dynamics, links);
    });
}

std::string summary(const Result& result) {
    return rethrow_as_api_error([&] { return emit_summary(result.state().model, result.state().dynamics); });
}

}  // namespace eomgen::api
