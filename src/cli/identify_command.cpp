// eomgen identify MODEL DATA.csv [--json FILE] [--weights W1,W2,...|--reweight] [--set NAME=VALUE,...]
//
// Least-squares estimate of the model's base parameters (derive --regressor) from
// measured q, qd, qdd, tau: the CSV that `eomgen simulate --out` writes
// (dynamics/measurements.hpp) and dynamics/identification.hpp for the method.
// Prints one line per base parameter (expression, estimate, standard deviation,
// relative standard deviation), the condition number, the residual RMS and the sample
// count. Exit status: 0 identified; 1 the data do not excite every base parameter
// (the ones left undetermined are named); 2 bad input (FILE:LINE:COL).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "model/input_file.hpp"
#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/identification.hpp"
#include "dynamics/measurements.hpp"
#include "dynamics/regressor.hpp"
#include "emitters/identification_json.hpp"
#include "model/model_loader.hpp"
#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"
#include "simulation/value_parser.hpp"

namespace eomgen {

namespace {

struct IdentifyArgs {
    std::string model, data, json, weights, set;
    bool reweight = false;
    bool quiet = false;
    ModelOptions model_options;
};

std::string sci(double v, int digits = 3) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(digits) << v;
    return s.str();
}

std::string read_data(const std::string& path) {
    return read_input_file(path, kMaxDataFileBytes, "data file");
}

int run_identify(const IdentifyArgs& args) {
    const Model model = load_any_model(args.model, {}, args.model_options);
    check_output_targets({args.json}, {args.model, args.data});
    print_warnings(model, std::cerr);
    const int n = model.dof();
    if (n == 0) throw std::invalid_argument(model.name + " has no moving joints to identify");
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(model.coordinate(i).name);
    const Measurements data = parse_measurements(read_data(args.data), args.data, names);

    const std::vector<double> values = run_parameter_values(model, args.set);
    IdentificationOptions options;
    if (!args.weights.empty()) options.joint_weights = ValueParser(model, values).list("--weights", args.weights);
    options.reweight = args.reweight;

    const Regressor r = standard_regressor(model);
    const BaseParameters b = base_parameters(model, r);
    CanonicalOrder order;
    GinacSyntax str(order);
    Identification id;
    try {
        id = identify(BaseRegressorEvaluator(model, b, values), data, options);
    } catch (const NotIdentifiable& e) {
        std::cerr << "eomgen identify: " << args.data << " does not excite every base parameter of " << model.name
                  << ": the stacked regressor has numerical rank " << e.rank << " < " << b.parameters.size()
                  << " base parameters, so these enter only in combinations the data leave undetermined "
                     "(not identifiable from these data; move every joint, with varied velocities and "
                     "accelerations):\n";
        for (int k : e.parameters)
            std::cerr << "  pi_base" << k + 1 << " = " << str(b.parameters[static_cast<size_t>(k)]) << "\n";
        return 1;
    }

    std::vector<PendingOutput> outputs;
    if (!args.json.empty()) outputs.push_back({args.json, identification_json(b, id, data, names)});
    write_outputs(outputs, {args.model, args.data});
    if (args.quiet) return 0;
    std::ostream& out = args.json == "-" ? std::cerr : std::cout;
    out << "identified " << b.parameters.size() << " base parameters of " << model.name << " from " << args.data << ": "
        << id.samples << " samples, " << id.rows << " equations"
        << (data.qdd_estimated ? " (accelerations by central differences of the velocities: no _ddot columns; first "
                                 "and last rows dropped)"
                               : "")
        << "\n";
    for (size_t k = 0; k < b.parameters.size(); ++k) {
        const int kk = static_cast<int>(k);
        out << "  pi_base" << k + 1 << " = " << str(b.parameters[k]) << ": " << std::setprecision(10)
            << id.estimate[kk] << " +- " << sci(id.std[kk], 2) << " (relative "
            << sci(id.std[kk] / std::abs(id.estimate[kk]), 2) << ")\n";
    }
    out << "condition number " << sci(id.condition_number) << " (columns scaled to unit norm: "
        << sci(id.scaled_condition_number) << ")\n";
    out << "residual RMS " << sci(id.residual_rms) << " (";
    for (int i = 0; i < n; ++i)
        out << (i ? ", " : "") << names[static_cast<size_t>(i)] << " " << sci(id.joint_residual_rms[i])
            << (options.joint_weights.empty() && !args.reweight ? "" : " weight " + sci(id.joint_weights[i]));
    out << ")\n";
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
    auto* w = sub->add_option("--weights", args->weights,
                              "W1,W2,...: one weight per joint, multiplying that joint's equations (e.g. the inverse "
                              "of its torque noise's standard deviation) (default all 1)");
    sub->add_flag("--reweight", args->reweight,
                  "Two passes: the second weights each joint's equations by the inverse RMS of its first-pass "
                  "residual")
        ->excludes(w);
    sub->add_option("--set", args->set,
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
