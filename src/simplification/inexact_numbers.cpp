#include "simplification/inexact_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

#include <cln/real.h>
#include <cln/real_ring.h>

#include "simplification/canonical_order.hpp"

#include "simplification/cse.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

constexpr double relative_noise = 1e-25;  // of the largest coefficient of the same sum
constexpr double absolute_noise = 1e-25;
constexpr long grid_digits = 30;

class PrecisionAtLeast {
public:
    explicit PrecisionAtLeast(long digits) : saved_(GiNaC::Digits) {
        if (GiNaC::Digits < digits) GiNaC::Digits = digits;
    }
    ~PrecisionAtLeast() { GiNaC::Digits = saved_; }
    PrecisionAtLeast(const PrecisionAtLeast&) = delete;
    PrecisionAtLeast& operator=(const PrecisionAtLeast&) = delete;

private:
    long saved_;
};

// |coefficient| of a term of a sum, and whether it is inexact.
double coefficient_magnitude(const ex& term, bool& inexact) {
    numeric c = 1;
    if (GiNaC::is_a<numeric>(term)) {
        c = GiNaC::ex_to<numeric>(term);
    } else if (GiNaC::is_a<GiNaC::mul>(term)) {
        for (size_t i = 0; i < term.nops(); ++i)
            if (GiNaC::is_a<numeric>(term.op(i))) c *= GiNaC::ex_to<numeric>(term.op(i));
    }
    inexact = is_inexact(c);
    return c.is_real() ? std::fabs(c.to_double()) : std::abs(c.to_double());
}

bool has_inexact(const ex& e, std::unordered_map<const GiNaC::basic*, std::pair<ex, bool>>& memo) {
    if (GiNaC::is_a<numeric>(e)) return is_inexact(GiNaC::ex_to<numeric>(e));
    const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = memo.find(node);
    if (it != memo.end()) return it->second.second;
    bool found = false;
    for (size_t i = 0; i < e.nops() && !found; ++i) found = has_inexact(e.op(i), memo);
    memo.emplace(node, std::make_pair(e, found));
    return found;
}

// x rounded to grid_digits significant digits: equal values computed by different
// paths (whose digits beyond ~38 differ) become the same number, so that GiNaC and
// value numbering see them as equal.
numeric on_grid(const numeric& x) {
    const double d = x.to_double();
    if (d == 0 || !std::isfinite(d)) return x;
    const long e10 = static_cast<long>(std::floor(std::log10(std::fabs(d))));
    const numeric scale = GiNaC::pow(numeric(10), numeric(grid_digits - 1 - e10));
    const cln::cl_R scaled = cln::the<cln::cl_R>((x * scale).to_cl_N());
    const numeric rounded(cln::cl_N(cln::round1(scaled)));
    PrecisionAtLeast p(working_digits);
    return GiNaC::ex_to<numeric>((rounded / scale).evalf());
}

class NoiseRemoval {
public:
    // `thorough`: also round to the grid and merge terms equal as doubles (for
    // results; a recursion's intermediates, whose terms are over distinct
    // temporaries, only lose their tiny terms: prepare_for_code merges what is
    // equal as doubles).
    explicit NoiseRemoval(bool thorough) : thorough_(thorough) {}

    ex operator()(const ex& e) {
        if (GiNaC::is_a<numeric>(e)) {
            const numeric& n = GiNaC::ex_to<numeric>(e);
            if (!is_inexact(n) || !n.is_real()) return e;
            if (std::abs(n.to_double()) < absolute_noise) return 0;
            return thorough_ ? ex(on_grid(n)) : e;
        }
        if (e.nops() == 0 || !has_inexact(e, inexact_)) return e;
        const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
        auto it = memo_.find(node);
        if (it != memo_.end()) return it->second.second;
        GiNaC::exvector ops;
        ops.reserve(e.nops());
        bool changed = false;
        for (size_t i = 0; i < e.nops(); ++i) {
            ops.push_back((*this)(e.op(i)));
            changed = changed || !ops.back().is_equal(e.op(i));
        }
        if (GiNaC::is_a<GiNaC::add>(e)) {
            double largest = 0;
            std::vector<double> size(ops.size());
            std::vector<bool> inexact(ops.size());
            for (size_t i = 0; i < ops.size(); ++i) {
                bool x = false;
                size[i] = coefficient_magnitude(ops[i], x);
                inexact[i] = x;
                largest = std::max(largest, size[i]);
            }
            // Terms whose non-numeric parts are equal as doubles are one term:
            // c1 R + c2 R' with R' differing from R only in digits beyond the
            // double (where the rounding of GiNaC's arithmetic lies) is (c1 + c2) R,
            // and nothing when c1 + c2 is what is left of a cancellation. GiNaC
            // keeps such terms apart, and whether it does depends on the order of
            // its arithmetic; the emitters' keys (CanonicalOrder) see one term.
            struct Group {
                ex rest;        // sign-normal form of the first term's non-numeric part
                numeric sum;    // of the coefficients, signs moved in
                double scale;   // sum of |coefficient|
                bool inexact;
            };
            std::map<std::uint64_t, Group> groups;
            std::vector<std::uint64_t> order_met;
            for (size_t i = 0; i < ops.size(); ++i) {
                if (inexact[i] && size[i] < relative_noise * largest) {
                    changed = true;
                    continue;
                }
                numeric c = 1;
                GiNaC::exvector rest_factors;
                if (GiNaC::is_a<numeric>(ops[i])) {
                    c = GiNaC::ex_to<numeric>(ops[i]);
                } else if (GiNaC::is_a<GiNaC::mul>(ops[i])) {
                    for (size_t k = 0; k < ops[i].nops(); ++k) {
                        if (GiNaC::is_a<numeric>(ops[i].op(k)))
                            c *= GiNaC::ex_to<numeric>(ops[i].op(k));
                        else
                            rest_factors.push_back(ops[i].op(k));
                    }
                } else {
                    rest_factors.push_back(ops[i]);
                }
                const ex rest = GiNaC::mul(rest_factors);
                const int s = thorough_ ? keys_.sign(rest) : 1;
                const std::uint64_t k = thorough_ ? keys_.magnitude(rest) : i;
                auto it = groups.find(k);
                if (it == groups.end()) {
                    groups.emplace(k, Group{s < 0 ? ex(-rest) : rest, s < 0 ? numeric(-c) : c, size[i], inexact[i]});
                    order_met.push_back(k);
                } else {
                    changed = true;
                    it->second.sum += s < 0 ? numeric(-c) : c;
                    it->second.scale += size[i];
                    it->second.inexact = it->second.inexact || inexact[i];
                }
            }
            GiNaC::exvector kept;
            for (auto k : order_met) {
                const Group& g = groups.at(k);
                numeric c = g.sum;
                if (g.inexact && c.is_real()) {
                    if (std::fabs(c.to_double()) < relative_noise * g.scale) continue;
                    if (thorough_) c = on_grid(c);
                }
                if (c.is_zero()) continue;
                kept.push_back(g.rest * c);
            }
            ops = std::move(kept);
        }
        const ex result = !changed                      ? e
                          : GiNaC::is_a<GiNaC::add>(e) ? ex(GiNaC::add(ops))
                                                        : with_operands(e, ops);
        memo_.emplace(node, std::make_pair(e, result));
        return result;
    }

private:
    std::unordered_map<const GiNaC::basic*, std::pair<ex, ex>> memo_;  // node -> (node, result)
    std::unordered_map<const GiNaC::basic*, std::pair<ex, bool>> inexact_;
    bool thorough_;
    CanonicalOrder keys_;
};

}  // namespace

ex to_working_precision(const ex& e) {
    PrecisionAtLeast p(working_digits);
    return GiNaC::evalf(e);
}

std::string shortest_double_text(double x) {
    if (x == 0) return "0.0";
    char buf[64];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    std::string s = buf;
    if (s.find_first_of(".en") == std::string::npos) s += ".0";
    return s;
}

bool is_inexact(const numeric& n) {
    if (n.is_real()) return !n.is_rational();
    return !n.real().is_rational() || !n.imag().is_rational();
}

std::vector<ex> without_rounding_noise(const std::vector<ex>& es) {
    NoiseRemoval remove(true);
    std::vector<ex> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(remove(e));
    return out;
}

ex without_rounding_noise(const ex& e) { return without_rounding_noise(std::vector<ex>{e})[0]; }

ex without_tiny_terms(const ex& e) { return NoiseRemoval(false)(e); }

}  // namespace eomgen
