// eomgen check MODEL EXPECTED (docs/expected-file.md): compares hand-derived results
// with the derived ones, entry by entry.
//
// EXPECTED is YAML with any of the keys M, C, H, G, D, tau, T, V; the library reads
// it and compares each entry (dynamics/expected_result.hpp), this file prints.
//
// For each entry: `M[1][1]: ok` or `M[1][1]: differs by D`, where D = expected −
// derived in the lecture's notation (so a student's m1/2 for m1/3 shows as
// "differs by m1*L1^2/6"). Equality is decided exactly by the trig-canonical form.
// Exit status: 0 all equal, 1 some entry differs, 2 bad input (FILE:LINE:COL).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/model_input.hpp"
#include "model/model_loader.hpp"
#include "dynamics/expected_result.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/notation.hpp"

namespace eomgen {

namespace {

struct CheckArgs {
    std::string model;
    std::string expected;
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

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
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int {
        const Model model = load_any_model(args->model, {}, args->model_options);
        print_warnings(model, std::cerr);
        const std::string text = read_expected_file(args->expected);
        const Dynamics d = derive_lagrange(model);
        const std::vector<ExpectedEntry> entries = read_expected_results(model, d, text, args->expected);
        Notation notation(model);
        int differ = 0;
        for (const auto& e : entries) {
            const EntryCheck verdict = check_expected_entry(model, e);
            if (!verdict.ok()) ++differ;
            switch (verdict.outcome) {
                case EntryCheck::Outcome::Equal: std::cout << e.label << ": ok\n"; break;
                case EntryCheck::Outcome::Differs:
                    std::cout << e.label << ": differs by " << notation.text(verdict.difference) << "\n";
                    break;
                case EntryCheck::Outcome::NumericallyEqual:
                    std::cout << e.label << ": ok (numerically, at 100 random states: too large to compare symbolically)\n";
                    break;
                case EntryCheck::Outcome::NumericallyDiffers:
                    std::cout << e.label << ": differs (numerically, largest relative difference "
                              << verdict.largest_relative_difference << " at 100 random states; too large to print)\n";
                    break;
            }
        }
        std::cout << entries.size() << " entr" << (entries.size() == 1 ? "y" : "ies") << " checked: "
                  << entries.size() - differ << " ok, " << differ << " differ"
                  << (differ ? " (difference = expected - derived)" : "") << "\n";
        check_stdout();
        return differ ? 1 : 0;
    };
    return c;
}

}  // namespace eomgen
