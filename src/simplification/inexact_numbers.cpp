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
    ex operator()(const ex& e) {
        if (GiNaC::is_a<numeric>(e)) {
            const numeric& n = GiNaC::ex_to<numeric>(e);
            if (!is_inexact(n) || !n.is_real()) return e;
            return std::abs(n.to_double()) < absolute_noise ? ex(0) : ex(on_grid(n));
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
            // Terms equal as doubles are one term: a - a' (a' differing from a only
            // in digits beyond the double, where the rounding of GiNaC's arithmetic
            // lies) is what is left of a cancellation, and a + a' is 2 a. GiNaC
            // keeps them apart, and whether it does depends on the order of its
            // arithmetic; the emitters' keys (CanonicalOrder) see one number.
            std::map<std::uint64_t, std::pair<size_t, int>> group;  // magnitude -> (first term, signed count)
            std::vector<std::uint64_t> magnitude(ops.size());
            for (size_t i = 0; i < ops.size(); ++i) {
                if (inexact[i] && size[i] < relative_noise * largest) {
                    changed = true;
                    magnitude[i] = 0;
                    continue;
                }
                magnitude[i] = keys_.magnitude(ops[i]);
                auto [it, fresh] = group.emplace(magnitude[i], std::make_pair(i, 0));
                it->second.second += keys_.sign(ops[i]);
                if (!fresh) changed = true;
            }
            GiNaC::exvector kept;
            for (size_t i = 0; i < ops.size(); ++i) {
                if (inexact[i] && size[i] < relative_noise * largest) continue;
                const auto& [first, count] = group.at(magnitude[i]);
                if (first != i || count == 0) continue;
                const int s = keys_.sign(ops[i]);
                kept.push_back(count == s ? ops[i] : ex(ops[i] * (count * s)));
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
    NoiseRemoval remove;
    std::vector<ex> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(remove(e));
    return out;
}

ex without_rounding_noise(const ex& e) { return without_rounding_noise(std::vector<ex>{e})[0]; }

}  // namespace eomgen
