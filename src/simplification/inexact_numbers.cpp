#include "simplification/inexact_numbers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>
#include <vector>

#include <cln/float.h>
#include <cln/real.h>
#include <cln/real_ring.h>

#include "simplification/canonical_order.hpp"

#include "simplification/cse.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

constexpr double relative_noise = 1e-25;  // of the value of the largest term of the same sum
constexpr double lone_noise = 1e-25;      // a result that is a floating-point number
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

// The numeric coefficient of a term of a sum, and its other factors (none for a
// number, the term itself for anything but a product), without forming their
// product.
numeric split_term(const ex& term, GiNaC::exvector& factors) {
    factors.clear();
    if (GiNaC::is_a<numeric>(term)) return GiNaC::ex_to<numeric>(term);
    if (!GiNaC::is_a<GiNaC::mul>(term)) {
        factors.push_back(term);
        return 1;
    }
    numeric c = 1;
    for (size_t i = 0; i < term.nops(); ++i) {
        if (GiNaC::is_a<numeric>(term.op(i)))
            c *= GiNaC::ex_to<numeric>(term.op(i));
        else
            factors.push_back(term.op(i));
    }
    return c;
}

// The same number, digit for digit: CLN compares floating-point numbers of
// different precisions at the lower one (5.0 at 17 digits equals 5 + 1e-25 at 40),
// which is no identity for a memo of what each number becomes.
bool same_number(const numeric& a, const numeric& b) {
    if (!a.is_equal(b)) return false;
    if (!a.is_real() || !b.is_real() || a.is_rational() || b.is_rational()) return a.is_rational() == b.is_rational();
    return cln::float_digits(cln::the<cln::cl_F>(a.to_cl_N())) == cln::float_digits(cln::the<cln::cl_F>(b.to_cl_N()));
}

double size_of(const numeric& c) { return c.is_real() ? std::fabs(c.to_double()) : std::abs(c.to_double()); }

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

}  // namespace

void Magnitudes::set(const GiNaC::symbol& s, double value) { symbols_[s] = value; }

double Magnitudes::of(const ex& e) {
    const double v = std::fabs(value(e));
    return std::isnan(v) ? HUGE_VAL : v;
}

double Magnitudes::value(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) {
        const numeric& n = GiNaC::ex_to<numeric>(e);
        return n.is_real() ? n.to_double() : std::abs(n.to_double());
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        auto s = symbols_.find(e);
        if (s != symbols_.end()) return s->second;
        // FNV-1a of the name: the same sample value in every run.
        std::uint64_t h = 14695981039346656037ull;
        for (unsigned char c : GiNaC::ex_to<GiNaC::symbol>(e).get_name()) h = (h ^ c) * 1099511628211ull;
        const double v = 0.6 + 0.8 * static_cast<double>(h >> 11) / 9007199254740992.0;
        symbols_.emplace(e, v);
        return v;
    }
    const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
    auto it = memo_.find(node);
    if (it != memo_.end()) return it->second.second;
    double v = 1;
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        // The operands' values in an order of their own, smallest magnitude first:
        // GiNaC's order of the operands varies from run to run (hash order), and a sum
        // that cancels comes out as 0 in one order and as 1e-17 of its terms in
        // another, which would decide differently what is noise. (With an infinity or
        // NaN among them, the result is the same in any order.)
        std::vector<double> operands(e.nops());
        for (size_t i = 0; i < e.nops(); ++i) operands[i] = value(e.op(i));
        if (std::all_of(operands.begin(), operands.end(), [](double x) { return std::isfinite(x); }))
            std::sort(operands.begin(), operands.end(), [](double a, double b) {
                return std::fabs(a) < std::fabs(b) || (std::fabs(a) == std::fabs(b) && a < b);
            });
        const bool sum = GiNaC::is_a<GiNaC::add>(e);
        v = sum ? 0 : 1;
        for (double x : operands) v = sum ? v + x : v * x;
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
        v = std::pow(std::fabs(value(e.op(0))), value(e.op(1)));
    } else if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
        // By serial number: comparing names costs a string per node.
        const unsigned f = GiNaC::ex_to<GiNaC::function>(e).get_serial();
        const double x = value(e.op(0));
        if (f == GiNaC::sin_SERIAL::serial) v = std::sin(x);
        else if (f == GiNaC::cos_SERIAL::serial) v = std::cos(x);
        else if (f == GiNaC::tan_SERIAL::serial) v = std::tan(x);
        else if (GiNaC::ex_to<GiNaC::function>(e).get_name() == "sqrt") v = std::sqrt(std::fabs(x));
        else if (f == GiNaC::exp_SERIAL::serial) v = std::exp(std::min(x, 700.0));
        else if (f == GiNaC::log_SERIAL::serial) v = std::log(std::fabs(x));
        else if (f == GiNaC::abs_SERIAL::serial) v = std::fabs(x);
        else if (f == GiNaC::tanh_SERIAL::serial) v = std::tanh(x);
        else if (f == GiNaC::csgn_SERIAL::serial) v = x < 0 ? -1 : 1;
    } else if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 2 &&
               GiNaC::ex_to<GiNaC::function>(e).get_name() == "lanes") {
        // A pair of values (paired_derivative.hpp): the larger of the two.
        const double a = value(e.op(0)), b = value(e.op(1));
        v = std::fabs(a) >= std::fabs(b) ? a : b;
    } else if (GiNaC::is_a<GiNaC::constant>(e)) {
        v = GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double();
    }
    memo_.emplace(node, std::make_pair(e, v));
    return v;
}

namespace {

class NoiseRemoval {
public:
    // `thorough`: also round to the grid and merge terms equal as doubles (for
    // results; a recursion's intermediates, whose terms are over distinct
    // temporaries, only lose their tiny terms: prepare_for_code merges what is
    // equal as doubles).
    NoiseRemoval(bool thorough, Magnitudes* magnitudes)
        : thorough_(thorough), magnitudes_(magnitudes ? magnitudes : &own_magnitudes_) {}

    // A whole result: a lone floating-point number below the threshold is 0.
    ex result(const ex& e) {
        const ex r = (*this)(e);
        if (GiNaC::is_a<numeric>(r) && is_inexact(GiNaC::ex_to<numeric>(r)) &&
            size_of(GiNaC::ex_to<numeric>(r)) < lone_noise)
            return 0;
        return r;
    }

    ex operator()(const ex& e) {
        if (GiNaC::is_a<numeric>(e)) {
            const numeric& n = GiNaC::ex_to<numeric>(e);
            if (!is_inexact(n) || !n.is_real()) return e;
            return thorough_ ? ex(grid(n)) : e;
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
            // Each term's size: its value at the sample point.
            double largest = 0;
            std::vector<double> size(ops.size());
            std::vector<numeric> coefficient(ops.size());
            std::vector<GiNaC::exvector> factors(ops.size());
            for (size_t i = 0; i < ops.size(); ++i) {
                coefficient[i] = split_term(ops[i], factors[i]);
                size[i] = magnitudes_->of(ops[i]);
                largest = std::max(largest, size[i]);
            }
            // Terms whose non-numeric parts are equal as doubles are one term:
            // c1 R + c2 R' with R' differing from R only in digits beyond the
            // double (where the rounding of GiNaC's arithmetic lies) is (c1 + c2) R,
            // and nothing when c1 + c2 is what is left of a cancellation. GiNaC
            // keeps such terms apart, and whether it does depends on the order of
            // its arithmetic; the emitters' keys (CanonicalOrder) see one term.
            struct Group {
                size_t first;   // the first term met; its non-numeric part R = sign · N
                int sign;       // of R against its sign-normal form N
                numeric sum;    // of the coefficients of N (each term's sign moved in)
                double scale;   // sum of |coefficient|
                bool inexact;
            };
            std::map<std::uint64_t, Group> groups;
            std::vector<std::uint64_t> order_met;
            for (size_t i = 0; i < ops.size(); ++i) {
                const bool inexact = is_inexact(coefficient[i]);
                if (inexact && std::isfinite(largest) && size[i] < relative_noise * largest) {
                    changed = true;
                    continue;
                }
                const numeric& c = coefficient[i];
                const auto [s, k] = thorough_ ? keys_.product_sign_and_magnitude(factors[i])
                                              : std::pair<int, std::uint64_t>(1, i);
                const double scale = size_of(c);
                auto it = groups.find(k);
                if (it == groups.end()) {
                    groups.emplace(k, Group{i, s, s < 0 ? numeric(-c) : c, scale, inexact});
                    order_met.push_back(k);
                } else {
                    changed = true;
                    it->second.sum += s < 0 ? numeric(-c) : c;
                    it->second.scale += scale;
                    it->second.inexact = it->second.inexact || inexact;
                }
            }
            GiNaC::exvector kept;
            for (auto k : order_met) {
                const Group& g = groups.at(k);
                numeric c = g.sum;
                if (g.inexact && c.is_real()) {
                    if (std::fabs(c.to_double()) < relative_noise * g.scale) continue;
                    if (thorough_) c = grid(c);
                }
                if (c.is_zero()) continue;
                // The term is R · (sign · c), formed once (always: a term kept as it
                // came would keep the form GiNaC's hash order gave it, and what the
                // rest of the pass makes of it would differ from run to run).
                if (g.sign < 0) c = -c;
                GiNaC::exvector term = factors[g.first];
                term.push_back(c);
                kept.push_back(GiNaC::mul(term));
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
    // on_grid, once per distinct number (a large graph holds the same coefficient
    // many times, each occurrence a new object).
    numeric grid(const numeric& x) {
        auto& bucket = grid_[x.gethash()];
        for (const auto& [from, to] : bucket)
            if (same_number(from, x)) return to;
        bucket.emplace_back(x, on_grid(x));
        return bucket.back().second;
    }

    std::unordered_map<unsigned, std::vector<std::pair<numeric, numeric>>> grid_;
    std::unordered_map<const GiNaC::basic*, std::pair<ex, ex>> memo_;  // node -> (node, result)
    std::unordered_map<const GiNaC::basic*, std::pair<ex, bool>> inexact_;
    bool thorough_;
    Magnitudes own_magnitudes_;
    Magnitudes* magnitudes_;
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

bool written_as_decimal(const numeric& n) {
    if (!n.is_real()) return false;
    if (is_inexact(n)) return true;
    if (n.is_integer()) return false;
    numeric d = n.denom();
    if (d <= numeric(1000000)) return false;
    for (const int f : {2, 5})
        while (GiNaC::irem(d, numeric(f)).is_zero()) d = d / f;
    return d.is_equal(1);
}

std::vector<ex> without_rounding_noise(const std::vector<ex>& es, Magnitudes* magnitudes) {
    Magnitudes own;
    if (!magnitudes) magnitudes = &own;
    NoiseRemoval remove(true, magnitudes);
    std::vector<ex> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(remove.result(e));
    // A result that is all noise (what is left of an entry that is 0 in exact
    // arithmetic, such as 1e-41 cos(q1)) is 0: below 1e-25 of the largest result.
    double largest = 0;
    std::vector<double> size(out.size());
    for (size_t i = 0; i < out.size(); ++i) {
        size[i] = magnitudes->of(out[i]);
        if (std::isfinite(size[i])) largest = std::max(largest, size[i]);
    }
    std::unordered_map<const GiNaC::basic*, std::pair<ex, bool>> inexact;
    for (size_t i = 0; i < out.size(); ++i)
        if (size[i] < relative_noise * largest && has_inexact(out[i], inexact)) out[i] = 0;
    return out;
}

ex without_rounding_noise(const ex& e, Magnitudes* magnitudes) {
    return without_rounding_noise(std::vector<ex>{e}, magnitudes)[0];
}

ex without_tiny_terms(const ex& e, Magnitudes* magnitudes) { return NoiseRemoval(false, magnitudes).result(e); }

namespace {

// p/q with q ≤ 10⁶ and |p| ≤ 10¹² within 1e-30 |x| of x, by the convergents of
// x's continued fraction; none when there is no such fraction. (A large float is
// always an integer to within its 40 digits, and a product of such integers may
// not fit a double: only short fractions are made exact.)
std::optional<numeric> short_fraction(const numeric& x) {
    if (x.is_zero()) return numeric(0);
    const numeric largest(1000000000000LL);
    if (GiNaC::abs(x) > largest) return std::nullopt;
    const numeric tolerance = GiNaC::abs(x) * numeric(1, 1000000) * numeric(1, 1000000) * numeric(1, 1000000) *
                              numeric(1, 1000000) * numeric(1, 1000000);
    numeric h0 = 0, h1 = 1, k0 = 1, k1 = 0;  // convergents h/k
    numeric rest = x;
    for (int i = 0; i < 40; ++i) {
        const numeric a(cln::cl_N(cln::floor1(cln::the<cln::cl_R>(rest.to_cl_N()))));
        const numeric h = a * h1 + h0, k = a * k1 + k0;
        if (k > 1000000 || GiNaC::abs(h) > largest) return std::nullopt;
        h0 = h1;
        h1 = h;
        k0 = k1;
        k1 = k;
        const numeric r = h / k;
        if (GiNaC::abs(GiNaC::ex_to<numeric>((x - r).evalf())) <= tolerance) return r;
        const numeric frac = rest - a;
        if (frac.is_zero()) return std::nullopt;
        rest = GiNaC::ex_to<numeric>(ex(1 / frac).evalf());
    }
    return std::nullopt;
}

class ShortFractions {
public:
    ex operator()(const ex& e) { return visit(e).first; }

private:
    // (the result, whether it differs from e)
    std::pair<ex, bool> visit(const ex& e) {
        if (GiNaC::is_a<numeric>(e)) {
            const numeric& n = GiNaC::ex_to<numeric>(e);
            if (!n.is_real() || !is_inexact(n)) return {e, false};
            const std::optional<numeric> f = fraction_of(n);
            return f ? std::make_pair(ex(*f), true) : std::make_pair(e, false);
        }
        if (e.nops() == 0) return {e, false};
        const auto it = memo_.find(&GiNaC::ex_to<GiNaC::basic>(e));
        if (it != memo_.end()) return it->second.result;
        GiNaC::exvector children;
        children.reserve(e.nops());
        bool changed = false;
        for (size_t i = 0; i < e.nops(); ++i) {
            auto [child, child_changed] = visit(e.op(i));
            children.push_back(child);
            changed = changed || child_changed;
        }
        const std::pair<ex, bool> result{changed ? with_operands(e, children) : e, changed};
        memo_.emplace(&GiNaC::ex_to<GiNaC::basic>(e), Entry{e, result});
        return result;
    }
    // short_fraction, once per distinct number (a large graph holds the same
    // coefficient many times, each occurrence a new object).
    std::optional<numeric> fraction_of(const numeric& x) {
        auto& bucket = fractions_[x.gethash()];
        for (const auto& [from, to] : bucket)
            if (same_number(from, x)) return to;
        bucket.emplace_back(x, short_fraction(x));
        return bucket.back().second;
    }
    struct Entry {
        ex keep_alive;  // the node's address stays valid while it is a key
        std::pair<ex, bool> result;
    };
    std::unordered_map<const GiNaC::basic*, Entry> memo_;
    std::unordered_map<unsigned, std::vector<std::pair<numeric, std::optional<numeric>>>> fractions_;
};

}  // namespace

std::vector<ex> with_short_fractions(const std::vector<ex>& es) {
    ShortFractions f;
    std::vector<ex> out;
    out.reserve(es.size());
    for (const auto& e : es) out.push_back(f(e));
    return out;
}

}  // namespace eomgen
