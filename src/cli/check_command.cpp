// eomgen check MODEL EXPECTED (docs/expected-file.md): compares hand-derived results
// with the derived ones, entry by entry.
//
// EXPECTED is YAML with any of the keys M, C, H, G, D, tau, T, V; the library reads
// it and compares each entry (dynamics/expected_result.hpp), this file prints.
//
// For each entry: `M[1][1]: ok` or `M[1][1]: differs by D`, where D = expected −
// derived in the lecture's notation (so a student's m1/2 for m1/3 shows as
// "differs by m1*L1^2/6"). Equality is decided exactly by the trig-canonical form;
// a V off by a constant and a C whose rows give C q̇ = H pass, saying so.
// Exit status: 0 all equal, 1 some entry differs, 2 bad input (FILE:LINE:COL).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/model_input.hpp"
#include "cli/output_file.hpp"
#include "eomgen/check.hpp"
#include "model/model_loader.hpp"

namespace eomgen {

namespace {

struct CheckArgs {
    std::string model;
    std::string expected;
    bool christoffel = false;    // --christoffel
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

// Loads, checks and prints through the library's API; the exit status.
int run_check(const CheckArgs& args) {
    const api::LoadedModel model = api::load(args.model, api_model_options(args.model_options));
    for (const std::string& w : model.warnings()) std::cerr << w << "\n";
    api::CheckOptions check_options;
    check_options.christoffel = args.christoffel;
    const api::CheckReport report = api::check(model, args.expected, check_options);
    std::cout << report.text;
    check_stdout();
    return report.ok() ? 0 : 1;
}

}  // namespace

Command add_check_command(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* sub = app.add_subcommand(
        "check",
        "Compare hand-derived results (M, H, G, tau, C, D, T, V) with the derived ones (docs/expected-file.md)");
    sub->add_option("MODEL", args->model, "Model file (YAML, docs/model-file.md, or URDF by its .urdf extension)")
        ->required();
    sub->add_option("EXPECTED", args->expected,
                    "Expected results (YAML: keys M, H, G, tau, C, D, T, V; null skips an entry). Expressions may use "
                    "sin/cos and the lecture's abbreviations S1 = sin(theta1), C12 = cos(theta1 + theta2). A "
                    "mismatch prints 'differs by EXPECTED - DERIVED'")
        ->required();
    sub->add_flag("--christoffel", args->christoffel,
                  "C passes only as the matrix of the Christoffel symbols of M; without it, any C whose rows, "
                  "given whole, satisfy C q_dot = H passes (C is not unique)");
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int { return run_located(args->model, [&] { return run_check(*args); }); };
    return c;
}

}  // namespace eomgen
