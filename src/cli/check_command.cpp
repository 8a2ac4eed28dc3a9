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
    bool christoffel = false;    // --christoffel
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

// What an entry of C that differs from the Christoffel C adds about its row.
std::string factorization_note(const ExpectedEntry& e, const EntryCheck& v) {
    if (e.key != "C") return "";
    const std::string row = std::to_string(e.row + 1);
    if (v.row_gives_H)
        return " (but row " + row + " gives C q_dot = H: a valid factorization, not the Christoffel one)";
    return " (C is not unique: give the whole row " + row + " to check C q_dot = H instead)";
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
    c.run = [args]() -> int {
        return run_located(args->model, [&]() -> int {
            const Model model = load_any_model(args->model, {}, args->model_options);
            print_warnings(model, std::cerr);
            const std::string text = read_expected_file(args->expected);
            const Dynamics d = derive_lagrange(model);
            const std::vector<ExpectedEntry> entries = read_expected_results(model, d, text, args->expected);
            Notation notation(model);
            CheckOptions options;
            options.christoffel = args->christoffel;
            const std::vector<EntryCheck> verdicts = check_expected_entries(model, d, entries, options);
            int differ = 0;
            for (size_t k = 0; k < entries.size(); ++k) {
                const ExpectedEntry& e = entries[k];
                const EntryCheck& verdict = verdicts[k];
                if (!verdict.ok()) ++differ;
                switch (verdict.outcome) {
                    case EntryCheck::Outcome::Equal: std::cout << e.label << ": ok\n"; break;
                    case EntryCheck::Outcome::Differs:
                        std::cout << e.label << ": differs by " << notation.text(verdict.difference)
                                  << factorization_note(e, verdict) << "\n";
                        break;
                    case EntryCheck::Outcome::NumericallyEqual:
                        std::cout << e.label << ": ok (numerically, at 100 random states: too large to compare symbolically)\n";
                        break;
                    case EntryCheck::Outcome::NumericallyDiffers:
                        std::cout << e.label << ": differs (numerically, largest relative difference "
                                  << verdict.largest_relative_difference << " at 100 random states; too large to print)"
                                  << factorization_note(e, verdict) << "\n";
                        break;
                    case EntryCheck::Outcome::EqualUpToConstant:
                        std::cout << e.label << ": ok (equal up to the constant " << notation.text(verdict.difference)
                                  << ": V is defined up to a constant, here another reference height)\n";
                        break;
                    case EntryCheck::Outcome::OtherFactorization:
                        std::cout << e.label << ": ok (another factorization: it differs from the Christoffel C"
                                  << (verdict.difference.is_zero() ? std::string()
                                                                    : " by " + notation.text(verdict.difference))
                                  << ", but row " << e.row + 1
                                  << " gives the same C q_dot = H; --christoffel demands the Christoffel C)\n";
                        break;
                }
            }
            std::cout << entries.size() << " entr" << (entries.size() == 1 ? "y" : "ies") << " checked: "
                      << entries.size() - differ << " ok, " << differ << " differ"
                      << (differ ? " (difference = expected - derived)" : "") << "\n";
            check_stdout();
            return differ ? 1 : 0;
        });
    };
    return c;
}

}  // namespace eomgen
