// eomgen identify MODEL DATA.csv [--json FILE] [--weights W1,W2,...|--reweight] [--set NAME=VALUE,...]
//
// Least-squares estimate of the model's base parameters (derive --regressor) from
// measured q, qd, qdd, tau: the CSV that `eomgen simulate --out` writes. The
// library does it (include/eomgen/identify.hpp; dynamics/identification.hpp for the
// method); this file parses the options and writes the results.
// Prints one line per base parameter (expression, estimate, standard deviation,
// relative standard deviation), the condition number, the residual RMS and the sample
// count. Exit status: 0 identified; 1 the data do not excite every base parameter
// (the ones left undetermined are named); 2 bad input (FILE:LINE:COL).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "eomgen/identify.hpp"

namespace eomgen {

namespace {

struct IdentifyArgs {
    std::string model, data, json;
    api::IdentifyOptions options;  // --weights, --reweight, --set
    bool quiet = false;
    ModelOptions model_options;
};

// Loads, identifies and prints through the library's API; the exit status.
int run_identify(const IdentifyArgs& args) {
    const api::LoadedModel model = api::load(args.model, api_model_options(args.model_options));
    check_output_targets({args.json}, {args.model, args.data});
    for (const std::string& w : model.warnings()) std::cerr << w << "\n";
    const api::IdentifyReport report = api::identify(model, args.data, args.options);
    if (!report.identified) {
        std::cerr << report.text;
        return 1;
    }
    std::vector<PendingOutput> outputs;
    if (!args.json.empty()) outputs.push_back({args.json, report.json});
    write_outputs(outputs, {args.model, args.data});
    if (args.quiet) return 0;
    (args.json == "-" ? std::cerr : std::cout) << report.text;
    check_stdout();
    return 0;
}

}  // namespace

Command add_identify_command(CLI::App& app) {
    auto args = std::make_shared<IdentifyArgs>();
    CLI::App* sub = app.add_subcommand(
        "identify",
        "Estimate the base inertial parameters (derive --regressor) from measured q, qd, qdd, tau by least squares");
    sub->footer(
        "DATA is a CSV with a header naming the columns, as eomgen simulate --out writes it: per joint NAME, NAME_dot, "
        "NAME_ddot and tau_NAME (other columns are ignored; without the NAME_ddot columns the accelerations are "
        "estimated by central differences of NAME_dot over the column t). Exit status 1 when the data do not excite "
        "every base parameter (a joint that never moves, ...), naming those left undetermined.\n"
        "Example: eomgen simulate models/two_link_planar.yaml --via \"1, -1; -0.5, 2\" --to \"0.3, -0.7\" --out run.csv\n"
        "         eomgen identify models/two_link_planar.yaml run.csv --json id.json");
    sub->add_option("MODEL", args->model, "Model file (YAML, docs/model-file.md, or URDF)")->required();
    sub->add_option("DATA", args->data, "Measured data, CSV (as eomgen simulate --out writes it)")->required();
    sub->add_option("--json", args->json,
                    "Write the estimates as JSON to FILE ('-' for stdout): base (expression, estimate, std, "
                    "relative_std), condition_number, residual_rms, samples, joints, ...");
    auto* w = sub->add_option("--weights", args->options.weights,
                              "W1,W2,...: one weight per joint, multiplying that joint's equations (e.g. the inverse "
                              "of its torque noise's standard deviation) (default all 1)");
    sub->add_flag("--reweight", args->options.reweight,
                  "Two passes: the second weights each joint's equations by the inverse RMS of its first-pass "
                  "residual")
        ->excludes(w);
    sub->add_option("--set", args->options.set,
                    "NAME=VALUE,...: values of the model's parameters that the regressor uses (lengths, g, ...) "
                    "(default: the model's values)");
    sub->add_flag("-q,--quiet", args->quiet, "Do not print the summary");
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int { return run_located(args->model, [args] { return run_identify(*args); }); };
    return c;
}

}  // namespace eomgen
