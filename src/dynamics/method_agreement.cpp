#include "dynamics/method_agreement.hpp"

#include <cmath>
#include <random>
#include <sstream>

#include "simplification/evaluator.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

struct Entry {
    std::string name;
    ex a, b;
};

std::vector<Entry> entries(const Model& model, const Dynamics& a, const Dynamics& b) {
    const int n = model.dof();
    std::vector<Entry> out;
    // 1-based, as `eomgen check` names entries.
    auto idx = [](const std::string& key, int i, int j = -1) {
        return key + "[" + std::to_string(i + 1) + "]" + (j >= 0 ? "[" + std::to_string(j + 1) + "]" : "");
    };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) out.push_back({idx("M", i, j), a.M[i][j], b.M[i][j]});
    for (int i = 0; i < n; ++i) out.push_back({idx("H", i), a.H[i], b.H[i]});
    for (int i = 0; i < n; ++i) out.push_back({idx("G", i), a.G[i], b.G[i]});
    for (int i = 0; i < n; ++i) out.push_back({idx("tau", i), a.tau[i], b.tau[i]});
    return out;
}

// A uniform double in [lo, hi) from one draw (portable, unlike std distributions).
double uniform(std::mt19937& e, double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(e()) / 4294967296.0);
}

}  // namespace

Agreement compare_methods(const Model& model, const Dynamics& a, const Dynamics& b, const AgreementOptions& options) {
    Agreement r;
    r.tolerance = options.tolerance;
    const std::vector<Entry> es = entries(model, a, b);
    if (options.symbolic) {
        // The canonical forms are bounded (the results may be shared graphs, whose
        // expansion has no bound): past it, the numeric comparison decides alone.
        try {
            std::vector<std::string> mismatches;
            for (const auto& e : es)
                if (!trig_equal(e.a, e.b, 1e-9, options.symbolic_term_budget)) mismatches.push_back(e.name);
            r.symbolic_checked = true;
            r.symbolic_mismatches = std::move(mismatches);
        } catch (const TrigFormTooLarge&) {
            r.symbolic_checked = false;
        }
    }
    if (options.states <= 0) return r;

    // Inputs: q, q̇, q̈, then the parameters (their values fixed).
    std::vector<ex> outputs;
    for (const auto& e : es) {
        outputs.push_back(e.a);
        outputs.push_back(e.b);
    }
    std::vector<GiNaC::symbol> inputs;
    for (const auto& v : {model.q(), model.qd(), model.qdd()}) inputs.insert(inputs.end(), v.begin(), v.end());
    const int n = model.dof();
    std::vector<double> x(inputs.size(), 0.0);
    for (const auto& p : model.parameters) {
        inputs.push_back(p.symbol);
        x.push_back(p.value ? *p.value : 1.0);
    }
    const Evaluator eval(outputs, inputs);
    std::mt19937 rng(options.seed);
    std::vector<double> y(outputs.size());
    for (int k = 0; k < options.states; ++k) {
        for (int i = 0; i < n; ++i) {
            const bool prismatic = model.coordinate(i).type == JointType::Prismatic;
            x[i] = prismatic ? uniform(rng, -1, 1) : uniform(rng, -M_PI, M_PI);
            x[n + i] = uniform(rng, -2, 2);
            x[2 * n + i] = uniform(rng, -3, 3);
        }
        eval.evaluate(x.data(), y.data());
        for (size_t e = 0; e < es.size(); ++e) {
            const double va = y[2 * e], vb = y[2 * e + 1];
            const double err = std::isfinite(va) && std::isfinite(vb) ? std::abs(va - vb) / std::max(1.0, std::abs(va))
                                                                      : HUGE_VAL;
            if (err > r.worst_relative_error || r.worst_entry.empty()) {
                r.worst_relative_error = std::max(err, r.worst_relative_error);
                r.worst_entry = es[e].name;
            }
        }
    }
    r.states = options.states;
    return r;
}

std::string describe(const Agreement& g, const Dynamics& a, const Dynamics& b) {
    std::ostringstream s;
    s << "agreement of " << method_name(a.method) << " and " << method_name(b.method) << " (M, H, G, tau):\n";
    if (g.symbolic_checked) {
        if (g.symbolic_mismatches.empty()) {
            s << "  symbolic: every difference simplifies to 0\n";
        } else {
            s << "  symbolic: DIFFERENT in";
            for (const auto& m : g.symbolic_mismatches) s << " " << m;
            s << "\n";
        }
    } else {
        s << "  symbolic: not attempted (model too large)\n";
    }
    // An agreement is reported as the decade above the largest difference: the
    // digits of a round-off difference, and the entry where it is largest, depend on
    // the order of the floating-point arithmetic, which varies from run to run.
    if (g.states > 0) {
        s << "  numeric: " << g.states << " random states, largest relative difference ";
        if (g.worst_relative_error <= g.tolerance) {
            if (g.worst_relative_error > 0)
                s << "below 1e" << static_cast<int>(std::ceil(std::log10(g.worst_relative_error)));
            else
                s << "0";
            s << ", tolerance " << g.tolerance << ": agree\n";
        } else {
            s << g.worst_relative_error << " (" << g.worst_entry << "), tolerance " << g.tolerance << ": DISAGREE\n";
        }
    }
    s << (g.ok() ? "  the methods agree\n" : "  the methods DISAGREE\n");
    return s.str();
}

}  // namespace eomgen
