#include "dynamics/expected_result.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "model/input_file.hpp"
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
                              A[i][j], out, key, i, j);
                }
            } else if (key == "H" || key == "G" || key == "D" || key == "tau") {
                const ExVector& v = key == "H" ? d_.H : key == "G" ? d_.G : key == "D" ? d_.D : d_.tau;
                list(value, key, n);
                for (int i = 0; i < n; ++i) entry(value[i], key + "[" + std::to_string(i + 1) + "]", v[i], out, key, i);
            } else {  // T or V
                entry(value, key, key == "T" ? d_.T : d_.V, out, key);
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
               std::vector<ExpectedEntry>& out, const std::string& key, int row = -1, int column = -1) {
        if (node.IsNull()) return;
        if (!node.IsScalar()) throw ModelError(where(file_, node), label + " must be an expression (a string)");
        out.push_back({label, parse_expression(node.as<std::string>(), table_, where(file_, node)), derived, key, row,
                       column});
    }

    const Model& model_;
    const Dynamics& d_;
    std::string file_;
    GiNaC::symtab table_;
};

// Bound on the canonical forms of a symbolic comparison (trig_terms' max_terms).
constexpr size_t kSymbolicBudget = 2000;

// The values of `es` at 100 states drawn from `seed` (coordinates, velocities and
// accelerations uniform in [-3, 3]), parameters at their defaults (1 without one):
// one row per state.
std::vector<std::vector<double>> at_random_states(const Model& model, const std::vector<GiNaC::ex>& es,
                                                  unsigned seed) {
    std::vector<GiNaC::symbol> inputs;
    for (const auto& v : {model.q(), model.qd(), model.qdd()}) inputs.insert(inputs.end(), v.begin(), v.end());
    GiNaC::exmap constants = model.default_values();
    for (const auto& p : model.parameters)
        if (!p.value) constants[p.symbol] = 1;
    const Evaluator eval(es, inputs, constants);
    std::mt19937 rng(seed);
    std::vector<double> x(inputs.size());
    std::vector<std::vector<double>> rows(100, std::vector<double>(es.size()));
    for (auto& y : rows) {
        for (auto& v : x) v = -3.0 + 6.0 * (static_cast<double>(rng()) / 4294967296.0);
        eval.evaluate(x.data(), y.data());
    }
    return rows;
}

// The largest |a − b| / max(1, |b|) at 100 seeded random states, parameters at their
// defaults (1 without one); +infinity where either is not finite.
double numeric_difference(const Model& model, const GiNaC::ex& a, const GiNaC::ex& b) {
    double worst = 0;
    for (const auto& y : at_random_states(model, {a, b}, 20261215)) {
        const double err = std::abs(y[0] - y[1]) / std::max(1.0, std::abs(y[1]));
        worst = std::isfinite(err) ? std::max(worst, err) : HUGE_VAL;
    }
    return worst;
}

// Whether e (too large to compare symbolically) is the same number at 100 seeded
// random states, to 1e-9 of its size; that number in `value`.
bool numerically_constant(const Model& model, const GiNaC::ex& e, double& value) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    const auto rows = at_random_states(model, {e}, 20261216);
    for (const auto& y : rows) {
        if (!std::isfinite(y[0])) return false;
        lo = std::min(lo, y[0]);
        hi = std::max(hi, y[0]);
    }
    value = rows.front()[0];
    return hi - lo <= 1e-9 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)));
}

// Whether e depends on none of the coordinates, velocities and accelerations.
bool free_of_state(const Model& model, const GiNaC::ex& e) {
    for (const auto& v : {model.q(), model.qd(), model.qdd()})
        for (const auto& s : v)
            if (e.has(s)) return false;
    return true;
}

}  // namespace

std::string read_expected_file(const std::string& path) {
    return read_input_file(path, kMaxExpectedFileBytes, "expected-result file");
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

std::vector<EntryCheck> check_expected_entries(const Model& model, const Dynamics& d,
                                               const std::vector<ExpectedEntry>& entries, const CheckOptions& options) {
    std::vector<EntryCheck> out;
    out.reserve(entries.size());
    for (const auto& e : entries) out.push_back(check_expected_entry(model, e));

    // V up to a constant.
    for (size_t k = 0; k < entries.size(); ++k) {
        if (entries[k].key != "V" || out[k].ok()) continue;
        if (out[k].outcome == EntryCheck::Outcome::Differs && free_of_state(model, out[k].difference)) {
            out[k].outcome = EntryCheck::Outcome::EqualUpToConstant;
        } else if (out[k].outcome == EntryCheck::Outcome::NumericallyDiffers) {
            double c = 0;
            if (numerically_constant(model, entries[k].expected - entries[k].derived, c)) {
                out[k].outcome = EntryCheck::Outcome::EqualUpToConstant;
                out[k].difference = c;
            }
        }
    }

    // C row by row: a row given whole with the derived C q̇ is a factorization of H.
    const int n = model.dof();
    const auto qd = model.qd();
    for (int i = 0; i < n; ++i) {
        std::vector<size_t> row(static_cast<size_t>(n), entries.size());
        bool differs = false;
        for (size_t k = 0; k < entries.size(); ++k)
            if (entries[k].key == "C" && entries[k].row == i) {
                row[static_cast<size_t>(entries[k].column)] = k;
                differs = differs || !out[k].ok();
            }
        if (!differs || std::count(row.begin(), row.end(), entries.size()) > 0) continue;
        GiNaC::ex Cqd = 0;
        for (int j = 0; j < n; ++j) Cqd += entries[row[static_cast<size_t>(j)]].expected * qd[j];
        if (!check_expected_entry(model, ExpectedEntry{"", Cqd, d.H[i], "H", i, -1}).ok()) continue;
        for (size_t k : row) {
            if (out[k].ok()) continue;
            out[k].row_gives_H = true;
            if (!options.christoffel) out[k].outcome = EntryCheck::Outcome::OtherFactorization;
        }
    }
    return out;
}

}  // namespace eomgen
