// eomgen::api::simulate (include/eomgen/simulate.hpp), as `eomgen simulate` runs it:
// the run planned from the options (simulation/run_plan.hpp), the dynamics derived
// once and compiled into the cache (simulation/compiled_dynamics.hpp) or taped, the
// integration, and what is reported of it (simulation/run_report.hpp).
#include "eomgen/simulate.hpp"

#include <iomanip>
#include <memory>
#include <sstream>

#include "api/state.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/cpp_emitter.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simulation/compiled_dynamics.hpp"
#include "simulation/plot.hpp"
#include "simulation/run_plan.hpp"
#include "simulation/run_report.hpp"
#include "simulation/run_table.hpp"
#include "simulation/simulation.hpp"
#include "simulation/tape_dynamics.hpp"

namespace eomgen::api {

namespace {

const char* kNamespace = "eom::simulated";

RunRequest run_request(const SimulateOptions& o) {
    RunRequest r;
    r.from = o.from;
    r.to = o.to;
    r.via = o.via;
    r.via_times = o.via_times;
    r.qd0 = o.qd0;
    r.duration = o.duration;
    r.profile = o.profile;
    r.cruise = o.cruise;
    r.controller = o.controller;
    r.gains = o.gains;
    r.noise = o.noise;
    r.seed = o.seed;
    r.mismatch = o.mismatch;
    r.set = o.set;
    r.free = o.free;
    r.rtol = o.rtol;
    r.atol = o.atol;
    r.stepper = o.stepper;
    r.rate = o.rate;
    return r;
}

void say(const SimulateOptions& options, const std::string& text) {
    if (options.note) options.note(text);
}

// The generated C++ of `code` compiled into the cache, or the tape when that fails.
std::unique_ptr<NumericDynamics> make_dynamics(const SimulateOptions& options, const CodePlan& code) {
    if (options.evaluator == SimulateOptions::Evaluator::Compiled) {
        try {
            const CppCode cpp = emit_cpp(code);
            std::vector<std::string> names;
            for (const auto& p : code.model.parameters) names.push_back(p.name);
            const std::string dir = options.cache_dir.empty() ? default_cache_dir() : options.cache_dir;
            auto c = load_compiled_dynamics(cpp.text, kNamespace, code.model.dof(), names,
                                            power_terms_code(code.model, code.lagrange), dir);
            if (!c->info().cache_hit) {
                std::ostringstream s;
                s << "eomgen simulate: compiled the dynamics of " << code.model.name << " in " << std::fixed
                  << std::setprecision(1) << c->info().compile_seconds << " s ("
                  << (c->info().cached ? "cached as " + c->info().library
                                       : std::string("not cached: neither XDG_CACHE_HOME nor HOME is set"))
                  << ")\n";
                say(options, s.str());
            }
            return c;
        } catch (const std::exception& e) {
            say(options, std::string("eomgen simulate: no compiled dynamics (") + e.what() +
                             "); falling back to the Evaluator tape (slower)\n");
        }
    }
    return std::make_unique<TapeDynamics>(code.model, code.lagrange);
}

}  // namespace

SimulationReport simulate(const LoadedModel& loaded, const SimulateOptions& options) {
    return rethrow_as_api_error(loaded.state().path, [&] {
        GiNaC::Digits = working_digits;
        Model model = loaded.state().model;
        if (options.damping_free)
            for (auto& l : model.links) l.joint.damping.reset();
        if (model.dof() == 0) throw std::invalid_argument(model.name + " has no moving joints to simulate");
        const RunRequest request = run_request(options);
        RunPlan plan = plan_run(model, request);

        // Dynamics: derived once, compiled (or taped), then run.
        CodeOptions code;
        code.namespace_name = kNamespace;
        const CodePlan inputs = plan_code(model, derive_lagrange(model), code);
        const std::unique_ptr<NumericDynamics> dynamics = make_dynamics(options, inputs);
        plan.setup.dynamics = dynamics.get();
        if (options.progress) plan.setup.progress = options.progress;
        const SimulationResult result = eomgen::simulate(plan.setup);

        SimulationReport report;
        const std::string what = run_description(plan, request);
        report.csv = run_table_csv(model.coordinate_names(), result);
        if (options.plot) report.png = render_plot(run_plot_spec(model, request, what, report.csv));
        report.text = run_summary(model, plan, request, result, dynamics->description(), dynamics->has_loads());
        report.samples = static_cast<int>(result.samples.size());
        for (size_t i = 0; i < result.max_error.size() && !request.free; ++i)
            if (plan.setup.actuated[i] && result.max_error[i] > report.max_tracking_error)
                report.max_tracking_error = result.max_error[i];
        report.max_energy_drift = result.max_energy_drift;
        return report;
    });
}

}  // namespace eomgen::api
