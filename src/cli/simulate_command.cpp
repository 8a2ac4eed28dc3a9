// eomgen simulate [MODEL] --to "pi/2, pi/2" [--from ...] [--via ...] --duration 10
//   --profile cubic|quintic|trapezoid [--controller none|pd|computed-torque]
//   [--gains kp,kd] [--noise SIGMA] [--mismatch NAME=FACTOR,...] --out run.csv --plot run.png
//
// Lecture 2's closing demo: plan a joint trajectory, compute the torques that
// realise it by inverse dynamics, feed them to the arm and watch it follow. The
// dynamics come from code generated for the model and compiled into a cache
// (src/simulation/compiled_dynamics.hpp), the Evaluator tape when no compiler is
// available.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "model/model_loader.hpp"
#include "cli/output_file.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/cpp_emitter.hpp"
#include "simulation/compiled_dynamics.hpp"
#include "simulation/plot.hpp"
#include "simulation/progress_bar.hpp"
#include "simulation/run_plan.hpp"
#include "simulation/run_table.hpp"
#include "simulation/simulation.hpp"
#include "simulation/summary_table.hpp"
#include "simulation/tape_dynamics.hpp"
#include "simulation/value_parser.hpp"

namespace eomgen {

namespace {

struct SimulateArgs {
    std::string model;
    RunRequest run;  // the plan, the controller, the integrator (simulation/run_plan.hpp)
    bool damping_free = false;
    std::string out, plot;
    std::string cache_dir;
    std::string evaluator = "compiled";
    bool quiet = false;
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

const char* kNamespace = "eom::simulated";

std::string fixed(double v, int precision = 3) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

std::string general(double v) {
    std::ostringstream s;
    s << std::setprecision(4) << v;
    return s.str();
}

std::string sci(double v) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << v;
    return s.str();
}

std::unique_ptr<NumericDynamics> make_dynamics(const SimulateArgs& args, const CodePlan& inputs) {
    if (args.evaluator == "compiled") {
        try {
            const CppCode code = emit_cpp(inputs);
            std::vector<std::string> names;
            for (const auto& p : inputs.model.parameters) names.push_back(p.name);
            const std::string dir = args.cache_dir.empty() ? default_cache_dir() : args.cache_dir;
            auto c = load_compiled_dynamics(code.text, kNamespace, inputs.model.dof(), names,
                                            power_terms_code(inputs.model, inputs.lagrange), dir);
            if (!c->info().cache_hit)
                std::cerr << "eomgen simulate: compiled the dynamics of " << inputs.model.name << " in "
                          << fixed(c->info().compile_seconds, 1) << " s ("
                          << (c->info().cached ? "cached as " + c->info().library
                                               : std::string("not cached: neither XDG_CACHE_HOME nor HOME is set"))
                          << ")\n";
            return c;
        } catch (const std::exception& e) {
            std::cerr << "eomgen simulate: no compiled dynamics (" << e.what()
                      << "); falling back to the Evaluator tape (slower)\n";
        }
    }
    return std::make_unique<TapeDynamics>(inputs.model, inputs.lagrange);
}

// What the controller does on an underactuated model (simulation/controller.hpp).
std::string underactuated_method(ControlLaw law) {
    const std::string pfl =
        "collocated partial feedback linearization: the actuated torques that give the actuated joints the "
        "commanded acceleration v, with the passive accelerations from the full dynamics (their rows of "
        "M qdd + H + G + D = 0), at the measured state";
    switch (law) {
        case ControlLaw::None: return pfl + ", v = qdd_ref (no feedback)";
        case ControlLaw::PD: return pfl + ", v = qdd_ref, plus PD on the actuated joints";
        case ControlLaw::ComputedTorque: return pfl + ", v = qdd_ref + Kd e' + Kp e on the actuated joints";
        case ControlLaw::Free: break;
    }
    return "free motion";
}

// The model, as `simulate` runs it.
Model simulated_model(const SimulateArgs& args) {
    Model model = args.model.empty() ? builtin_model() : load_any_model(args.model, {}, args.model_options);
    check_output_targets({args.out, args.plot}, {args.model});
    print_warnings(model, std::cerr);
    if (args.damping_free)
        for (auto& l : model.links) l.joint.damping.reset();
    if (model.dof() == 0) throw std::invalid_argument(model.name + " has no moving joints to simulate");
    return model;
}

std::vector<std::string> coordinate_names(const Model& model) {
    std::vector<std::string> names;
    for (int i = 0; i < model.dof(); ++i) names.push_back(model.coordinate(i).name);
    return names;
}

std::vector<bool> prismatic_coordinates(const Model& model) {
    std::vector<bool> prismatic;
    for (int i = 0; i < model.dof(); ++i) prismatic.push_back(model.coordinate(i).type == JointType::Prismatic);
    return prismatic;
}

// The CSV (--out) and the plot (--plot) of the run.
std::vector<PendingOutput> run_outputs(const SimulateArgs& args, const Model& model, const SimulationResult& result,
                                       const std::string& what) {
    const std::vector<std::string> names = coordinate_names(model);
    const std::vector<bool> prismatic = prismatic_coordinates(model);
    std::vector<PendingOutput> outputs;
    const std::string csv = run_table_csv(names, result);
    if (!args.out.empty()) outputs.push_back({args.out, csv});
    if (!args.plot.empty()) {
        const RunRequest& r = args.run;
        PlotSpec spec;
        spec.title = "eomgen simulate: " + (model.title.empty() ? model.name : model.title) + " — " + what +
                     (r.noise > 0 ? ", torque noise " + sci(r.noise) : "") +
                     (r.mismatch.empty() ? "" : ", mismatch " + r.mismatch);
        spec.coordinates = names;
        spec.prismatic = prismatic;
        spec.reference = !r.free;
        spec.torques = !r.free || r.noise > 0;  // a free run applies no torque but the noise
        spec.csv = csv;
        outputs.push_back({args.plot, render_plot(spec)});
    }
    return outputs;
}

// The per-joint table (no tracking error in free runs) and the largest tracking error.
void print_joint_table(std::ostream& out, const Model& model, const RunPlan& plan, const SimulationResult& result,
                       bool free) {
    const std::vector<std::string> names = coordinate_names(model);
    const std::vector<bool> prismatic = prismatic_coordinates(model);
    std::vector<std::string> headers = {"joint"};
    if (!free) headers.push_back("max error");
    headers.insert(headers.end(), {"peak torque", "peak power"});
    std::vector<std::vector<SummaryCell>> rows;
    size_t worst = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        if (result.max_error[i] > result.max_error[worst]) worst = i;
        std::vector<SummaryCell> row;
        if (!free)
            row.push_back(plan.setup.actuated[i] ? SummaryCell{sci(result.max_error[i]), prismatic[i] ? "m" : "rad"}
                                                 : SummaryCell{"passive", ""});
        row.push_back({general(result.peak_torque[i]), prismatic[i] ? "N" : "N·m"});
        row.push_back({general(result.peak_power[i]), "W"});
        rows.push_back(std::move(row));
    }
    out << summary_table(headers, names, rows);
    if (!free)
        out << "max tracking error: " << sci(result.max_error[worst]) << " " << (prismatic[worst] ? "m" : "rad") << " ("
            << names[worst] << ")\n";
}

// The energy E = T + V, where it went, and the drift net of it (simulation.hpp).
void print_energy(std::ostream& out, const SimulationResult& result, bool loads) {
    const Sample& end = result.samples.back();
    out << "energy: E(0) = " << fixed(result.initial_energy, 6) << " J, E(end) = " << fixed(end.T + end.V, 6)
        << " J, max |E - E(0)| = " << sci(result.max_energy_change) << " J\n";
    out << "energy in and out: work of the torques W_tau = " << fixed(end.work_torque, 6) << " J";
    if (loads) out << ", of the loads W_loads = " << fixed(end.work_loads, 6) << " J";
    out << ", dissipated by damping and friction E_dissipated = " << fixed(end.dissipated, 6) << " J\n";
    out << "energy drift: max |E - E(0) - W_tau" << (loads ? " - W_loads" : "")
        << " + E_dissipated| = " << sci(result.max_energy_drift) << " J";
    if (result.energy_scale > 0) out << " (relative " << sci(result.max_energy_drift / result.energy_scale) << ")";
    out << "\n";
}

int run_simulate(const SimulateArgs& args) {
    const Model model = simulated_model(args);
    RunPlan plan = plan_run(model, args.run);
    const RunRequest& r = args.run;

    // Dynamics: derived once, compiled (or taped), then run.
    CodeOptions code;
    code.namespace_name = kNamespace;
    const CodePlan inputs = plan_code(model, derive_lagrange(model), code);
    const std::unique_ptr<NumericDynamics> dynamics = make_dynamics(args, inputs);
    plan.setup.dynamics = dynamics.get();
    ProgressBar bar("simulating " + model.name);
    plan.setup.progress = [&](double f) { bar.update(f); };
    const SimulationResult result = simulate(plan.setup);
    bar.finish();

    const std::string what = r.free ? std::string("free motion")
                                    : std::string(profile_name(plan.profile)) + " profile, " + control_law_name(plan.law);
    write_outputs(run_outputs(args, model, result, what), {args.model});
    if (args.quiet) return 0;

    std::ostream& out = args.out == "-" ? std::cerr : std::cout;
    out << "simulated " << model.name << ": " << what << " over " << r.duration << " s, " << result.samples.size()
        << " samples at " << r.rate << " Hz\n";
    out << "dynamics: " << dynamics->description() << "\n";
    if (plan.underactuated() && !r.free)
        out << "underactuated: " << plan.passive_names << " passive (actuated: false): no torque there, no plan for "
            << (plan.passive_names.find(',') == std::string::npos ? "it" : "them") << "; "
            << underactuated_method(plan.law) << "\n";
    out << "integration: " << r.stepper << ", rtol " << sci(r.rtol) << ", atol " << sci(r.atol) << ": "
        << result.stats.accepted << " steps (" << result.stats.rejected << " rejected), " << result.stats.evaluations
        << " evaluations, " << fixed(result.wall_seconds, 3) << " s\n";
    print_joint_table(out, model, plan, result, r.free);
    print_energy(out, result, dynamics->has_loads());
    check_stdout();
    return 0;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* sub = app.add_subcommand(
        "simulate",
        "Plan a joint trajectory, compute the torques that realise it (inverse dynamics, optionally with feedback) "
        "and integrate the forward dynamics M qdd = tau - H - G - D under them");
    sub->footer(
        "Values are expressions: numbers, pi, sin cos tan sqrt exp and the model's parameters, e.g. --to \"pi/2, "
        "5*pi/6\". Lists separate joints by commas, via points by semicolons.\n"
        "Example (lecture 2): eomgen simulate models/two_link_general.yaml --to \"pi/2, pi/2\" --duration 10 "
        "--profile cubic --out run.csv --plot run.png");
    sub->add_option("MODEL", args->model,
                    "Model file (YAML, docs/model-file.md, or URDF by its .urdf extension); default: the built-in "
                    "lecture arm");
    sub->add_option("--from", args->run.from,
                    "Start position, one value per joint, passive joints included (default all 0)");
    sub->add_option("--to", args->run.to,
                    "Goal position, one value per joint (required unless --free); with passive joints "
                    "(actuated: false) one value per actuated joint");
    sub->add_option("--via", args->run.via,
                    "Via points between start and goal: \"q1, q2; q1, q2; ...\" (actuated joints only, like --to)");
    sub->add_option("--via-times", args->run.via_times,
                    "Times of the via points in s, increasing within (0, duration) (default: evenly spaced)");
    sub->add_option("--duration", args->run.duration, "Duration of the motion and of the simulation, s (default 10)");
    sub->add_option("--profile", args->run.profile,
                    "Trajectory profile: cubic (zero velocity at start and goal), quintic (also zero acceleration), "
                    "trapezoid (linear segments with parabolic blends, at rest at each point) (default cubic)")
        ->check(CLI::IsMember({"cubic", "quintic", "trapezoid"}));
    sub->add_option("--cruise", args->run.cruise,
                    "trapezoid: cruise speed over mean speed, in (1, 2] (default 1.5: blends of a third of a segment)");
    sub->add_option("--controller", args->run.controller,
                    "none: open loop, tau = inverse dynamics of the plan; pd: that feedforward plus Kp e + Kd e'; "
                    "computed-torque: tau = ID(q, qd, qdd_ref + Kd e' + Kp e) (default none)")
        ->check(CLI::IsMember({"none", "pd", "computed-torque"}));
    sub->add_option("--gains", args->run.gains,
                    "kp,kd for pd (N m/rad, N m s/rad) or computed-torque (1/s^2, 1/s); kp alone means kd = 2 sqrt(kp) "
                    "(default 100,20)");
    sub->add_option("--noise", args->run.noise,
                    "Standard deviation of Gaussian torque noise added to every joint, N m or N, one value held per "
                    "output interval (default 0)");
    sub->add_option("--seed", args->run.seed, "Seed of the torque noise (default 1)");
    sub->add_option("--mismatch", args->run.mismatch,
                    "NAME=FACTOR,...: the simulated plant's parameters are the model's times FACTOR (the torques "
                    "still use the model's)");
    sub->add_option("--set", args->run.set, "NAME=VALUE,...: parameter values for this run (model and plant)");
    sub->add_flag("--damping-free", args->damping_free, "Ignore the model's joint damping (D = 0)");
    sub->add_flag("--free", args->run.free, "Free motion: tau = 0 from --from with velocity --qd0, no plan");
    sub->add_option("--qd0", args->run.qd0, "Initial joint velocities, one value per joint (default all 0)");
    sub->add_option("--rtol", args->run.rtol, "Relative error tolerance of the integrator (default 1e-8)");
    sub->add_option("--atol", args->run.atol, "Absolute error tolerance of the integrator (default 1e-10)");
    sub->add_option("--stepper", args->run.stepper,
                    "Adaptive Runge-Kutta method: dopri5 (Dormand-Prince 5(4)) or cash-karp54 (default dopri5)")
        ->check(CLI::IsMember({"dopri5", "cash-karp54"}));
    sub->add_option("--rate", args->run.rate, "Output samples per second in the CSV (default 100)");
    sub->add_option("--out", args->out,
                    "Write the run as CSV to FILE ('-' for stdout): t, q, qd, qdd, tau, q_ref per joint, T, V, "
                    "W_tau, W_loads, E_dissipated (the work of the torques and loads and the dissipated energy since t = 0)");
    sub->add_option("--plot", args->plot,
                    "Draw positions against the reference, and torques, as PNG (gnuplot; a --free run without "
                    "--noise has no torques to draw)");
    sub->add_option("--cache-dir", args->cache_dir,
                    "Where compiled model dynamics are kept, a directory of yours with mode 0700 (default $XDG_CACHE_HOME/eomgen "
                    "or ~/.cache/eomgen; with neither variable set, nothing is kept)");
    sub->add_option("--evaluator", args->evaluator,
                    "compiled: generated C++ compiled into the cache (default; the tape when no compiler is found); "
                    "tape: the Evaluator tape")
        ->check(CLI::IsMember({"compiled", "tape"}));
    sub->add_flag("-q,--quiet", args->quiet, "Do not print the summary");
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int { return run_located(args->model, [args] { return run_simulate(*args); }); };
    return c;
}

}  // namespace eomgen
