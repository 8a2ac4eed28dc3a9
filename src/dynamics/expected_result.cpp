#include "dynamics/expected_result.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "model/expression.hpp"
#include "model/trig_abbreviations.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

namespace {

SourceLocation where(const std::string& file, const YAML::Node& node) {
    const YAML::Mark m = node.Mark();
    return SourceLocation{file, m.line + 1, m.column + 1};
}

class ExpectedReader {
public:
    ExpectedReader(const Model& model, const Dynamics& d, std::string file)
        : model_(model), d_(d), file_(std::move(file)), table_(model.symbols()) {}

    std::vector<ExpectedEntry> read(const std::string& text) {
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::ParserException& e) {
            throw ModelError(SourceLocation{file_, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
        }
        if (!root.IsMap()) throw ModelError(where(file_, root), "expected a mapping with keys M, C, H, G, D, tau, T, V");
        add_trig_abbreviations(model_, text, table_);
        const int n = model_.dof();
        std::vector<ExpectedEntry> out;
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

    void entry(const YAML::Node& node, const std::string& label, const GiNaC::ex& derived,
               std::vector<ExpectedEntry>& out) {
        if (node.IsNull()) return;
        if (!node.IsScalar()) throw ModelError(where(file_, node), label + " must be an expression (a string)");
        out.push_back({label, parse_expression(node.as<std::string>(), table_, where(file_, node)), derived});
    }

    const Model& model_;
    const Dynamics& d_;
    std::string file_;
    GiNaC::symtab table_;
};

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

std::string read_expected_file(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw ModelError(SourceLocation{path, 0, 0}, "cannot read the file");
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

std::vector<ExpectedEntry> read_expected_results(const Model& model, const Dynamics& d, const std::string& text,
                                                 const std::string& file) {
    return ExpectedReader(model, d, file).read(text);
}

EntryCheck check_expected_entry(const Model& model, const ExpectedEntry& entry) {
    EntryCheck c;
    try {
        if (trig_equal(entry.expected, entry.derived, 1e-9, kSymbolicBudget)) {
            c.outcome = EntryCheck::Outcome::Equal;
        } else {
            c.outcome = EntryCheck::Outcome::Differs;
            c.difference = trig_canonical(entry.expected - entry.derived, kSymbolicBudget);
        }
    } catch (const TrigFormTooLarge&) {
        c.largest_relative_difference = numeric_difference(model, entry.expected, entry.derived);
        c.outcome = c.largest_relative_difference <= 1e-9 ? EntryCheck::Outcome::NumericallyEqual
                                                          : EntryCheck::Outcome::NumericallyDiffers;
    }
    return c;
}

}  // namespace eomgen
