// eomgen check MODEL EXPECTED (docs/expected-file.md): compares hand-derived results
// with the derived ones, entry by entry.
//
// EXPECTED is YAML with any of the keys M, C (n×n lists), H, G, D, tau (lists of n)
// and T, V (scalars); any subset of entries, `null` skipping one. Each entry is an
// expression over the model's parameters, coordinates and their _dot/_ddot names,
// with sin/cos or the lecture's abbreviations: S1 = sin(theta1), C12 =
// cos(theta1 + theta2), one index digit per coordinate (a coordinate's index is
// its name's trailing digits); a parameter of the same name takes precedence.
//
// For each entry: `M[1][1]: ok` or `M[1][1]: differs by D`, where D = expected −
// derived in the lecture's notation (so a student's m1/2 for m1/3 shows as
// "differs by m1*L1^2/6"). Equality is decided exactly by the trig-canonical form.
// Exit status: 0 all equal, 1 some entry differs, 2 bad input (FILE:LINE:COL).
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <cmath>
#include <iostream>
#include <random>
#include <memory>
#include <set>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/model_input.hpp"
#include "model/model_loader.hpp"
#include "dynamics/lagrange.hpp"
#include "emitters/notation.hpp"
#include "model/expression.hpp"
#include "model/trig_abbreviations.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

namespace {

struct CheckArgs {
    std::string model;
    std::string expected;
    ModelOptions model_options;  // --allow-inconsistent-inertia
};

SourceLocation where(const std::string& file, const YAML::Node& node) {
    const YAML::Mark m = node.Mark();
    return SourceLocation{file, m.line + 1, m.column + 1};
}

struct Entry {
    std::string label;  // M[1][2]
    GiNaC::ex expected;
    GiNaC::ex derived;
};

class ExpectedReader {
public:
    ExpectedReader(const Model& model, const Dynamics& d, std::string file)
        : model_(model), d_(d), file_(std::move(file)), table_(model.symbols()) {}

    std::vector<Entry> read(const std::string& text) {
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw ModelError(SourceLocation{file_, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
        }
        if (!root.IsMap()) throw ModelError(where(file_, root), "expected a mapping with keys M, C, H, G, D, tau, T, V");
        add_trig_abbreviations(model_, text, table_);
        const int n = model_.dof();
        std::vector<Entry> out;
        for (const auto& kv : root) {
            const std::string key = kv.first.as<std::string>();
            const YAML::Node& value = kv.second;
            static const std::set<std::string> keys{"M", "C", "H", "G", "D", "tau", "T", "V"};
            if (!keys.count(key))
                throw ModelError(where(file_, kv.first),
                                 "unknown key '" + key + "' (expected M, C, H, G, D, tau, T or V)");
            if (value.IsNull()) continue;
            if (key == "M" || key == "C") {
                const ExMatrix& A = key == "M" ? d_.M : d_.C;
                list(value, key, n);
                for (int i = 0; i < n; ++i) {
                    if (value[i].IsNull()) continue;
                    list(value[i], key + "[" + std::to_string(i + 1) + "]", n);
                    for (int j = 0; j < n; ++j)
                        entry(value[i][j], key + "[" + std::to_string(i + 1) + "][" + std::to_string(j + 1) + "]",
                              A[i][j], out);
                }
            } else if (key == "H" || key == "G" || key == "D" || key == "tau") {
                const ExVector& v = key == "H" ? d_.H : key == "G" ? d_.G : key == "D" ? d_.D : d_.tau;
                list(value, key, n);
                for (int i = 0; i < n; ++i) entry(value[i], key + "[" + std::to_string(i + 1) + "]", v[i], out);
            } else {  // T or V
                entry(value, key, key == "T" ? d_.T : d_.V, out);
            }
        }
        return out;
    }

private:
    void list(const YAML::Node& node, const std::string& what, int n) const {
        if (!node.IsSequence() || static_cast<int>(node.size()) != n)
            throw ModelError(where(file_, node), what + " must be a list of " + std::to_string(n) + " entries (" +
                                                     model_.name + " has " + std::to_string(n) + " coordinates)");
    }

    void entry(const YAML::Node& node, const std::string& label, const GiNaC::ex& derived, std::vector<Entry>& out) {
        if (node.IsNull()) return;
        if (!node.IsScalar()) throw ModelError(where(file_, node), label + " must be an expression (a string)");
        out.push_back({label, parse_expression(node.as<std::string>(), table_, where(file_, node)), derived});
    }

    const Model& model_;
    const Dynamics& d_;
    std::string file_;
    GiNaC::symtab table_;
};

std::string read_text(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw ModelError(SourceLocation{path, 0, 0}, "cannot read the file");
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// Bound on the canonical forms of a symbolic comparison (trig_terms' max_terms).
constexpr size_t kSymbolicBudget = 2000;

// The largest |a − b| / max(1, |b|) at 100 seeded random states, parameters at their
// defaults (1 without one); +infinity where either is not finite.
double numeric_difference(const Model& model, const GiNaC::ex& a, const GiNaC::ex& b) {
    std::vector<GiNaC::symbol> inputs;
    for (const auto& v : {model.q(), model.qd(), model.qdd()}) inputs.insert(inputs.end(), v.begin(), v.end());
    GiNaC::exmap constants = model.default_values();
    for (const auto& p : model.parameters)
        if (!p.value) constants[p.symbol] = 1;
    const Evaluator eval({a, b}, inputs, constants);
    std::mt19937 rng(20261215);
    std::vector<double> x(inputs.size()), y(2);
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
        for (auto& v : x) v = -3.0 + 6.0 * (static_cast<double>(rng()) / 4294967296.0);
        eval.evaluate(x.data(), y.data());
        const double err = std::abs(y[0] - y[1]) / std::max(1.0, std::abs(y[1]));
        worst = std::isfinite(err) ? std::max(worst, err) : HUGE_VAL;
    }
    return worst;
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
    add_model_options(sub, args->model_options);
    Command c;
    c.app = sub;
    c.run = [args]() -> int {
        const Model model = load_any_model(args->model, {}, args->model_options);
        print_warnings(model, std::cerr);
        const std::string text = read_text(args->expected);
        const Dynamics d = derive_lagrange(model);
        const std::vector<Entry> entries = ExpectedReader(model, d, args->expected).read(text);
        Notation notation(model);
        int differ = 0;
        for (const auto& e : entries) {
            // Symbolically (exact for exact data, up to round-off for floating-point
            // data) while the canonical forms stay small; numerically past that (a
            // large model's results are shared graphs).
            try {
                if (trig_equal(e.expected, e.derived, 1e-9, kSymbolicBudget)) {
                    std::cout << e.label << ": ok\n";
                } else {
                    ++differ;
                    std::cout << e.label << ": differs by "
                              << notation.text(trig_canonical(e.expected - e.derived, kSymbolicBudget)) << "\n";
                }
            } catch (const TrigFormTooLarge&) {
                const double worst = numeric_difference(model, e.expected, e.derived);
                if (worst <= 1e-9) {
                    std::cout << e.label << ": ok (numerically, at 100 random states: too large to compare symbolically)\n";
                } else {
                    ++differ;
                    std::cout << e.label << ": differs (numerically, largest relative difference " << worst
                              << " at 100 random states; too large to print)\n";
                }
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
