// eomgen simulate [MODEL] --to "pi/2, pi/2" [--from ...] [--via ...] --duration 10
//   --profile cubic|quintic|trapezoid [--controller none|pd|computed-torque]
//   [--gains kp,kd] [--noise SIGMA] [--mismatch NAME=FACTOR,...] --out run.csv --plot run.png
//
// Lecture 2's closing demo: plan a joint trajectory, compute the torques that
// realise it by inverse dynamics, feed them to the arm and watch it follow. The
// library runs it (include/eomgen/simulate.hpp): the dynamics come from code
// generated for the model and compiled into a cache, the Evaluator tape when no
// compiler is available; this file parses the options and writes the results.
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "eomgen/simulate.hpp"
#include "simulation/progress_bar.hpp"

namespace eomgen {

namespace {

struct SimulateArgs {
    std::string model;
    api::SimulateOptions run;  // the plan, the controller, the integrator, the evaluator
    std::string evaluator = "compiled";
    std::string out, plot;
    bool quiet = false;
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

// Loads, simulates and prints through the library's API; the exit status.
int run_simulate(SimulateArgs args) {
    const api::LoadedModel model = api::load(args.model, api_model_options(args.model_options));
    check_output_targets({args.out, args.plot}, {args.model});
    for (const std::string& w : model.warnings()) std::cerr << w << "\n";
    api::SimulateOptions& run = args.run;
    run.evaluator =
        args.evaluator == "tape" ? api::SimulateOptions::Evaluator::Tape : api::SimulateOptions::Evaluator::Compiled;
    run.plot = !args.plot.empty();
    run.note = [](const std::string& text) { std::cerr << text; };
    std::optional<ProgressBar> bar;  // from the integration's start, not the derivation's
    run.progress = [&](double f) {
        if (!bar) bar.emplace("simulating " + model.name());
        bar->update(f);
    };
    const api::SimulationReport report = api::simulate(model, run);
    if (bar) bar->finish();

    std::vector<PendingOutput> outputs;
    if (!args.out.empty()) outputs.push_back({args.out, report.csv});
    if (!args.plot.empty()) outputs.push_back({args.plot, report.png});
    write_outputs(outputs, {args.model});
    if (args.quiet) return 0;
    (args.out == "-" ? std::cerr : std::cout) << report.text;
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
    sub->add_flag("--damping-free", args->run.damping_free, "Ignore the model's joint damping (D = 0)");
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
    sub->add_option("--cache-dir", args->run.cache_dir,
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
