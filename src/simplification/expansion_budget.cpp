#include "simplification/expansion_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <unordered_map>

namespace eomgen {

using GiNaC::ex;

namespace {

constexpr double saturated = 1e300;

double capped(double x) { return std::isfinite(x) ? std::min(x, saturated) : saturated; }

// A binomial coefficient computed through lgamma, rounded to the integer it is
// (exp(lgamma) is off in the last digits) while that is representable.
double whole(double x) { return x < 1e15 ? std::round(x) : capped(x); }

// C(k + n − 1, n) for k ≥ 1 terms and n ≥ 1: the number of products of n of them.
double multisets(double k, double n) {
    if (k <= 1) return 1;
    return whole(std::exp(std::lgamma(k + n) - std::lgamma(n + 1) - std::lgamma(k)));
}

bool positive_integer_power(const ex& e) {
    return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
           GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer();
}

class MultinomialBound {
public:
    double operator()(const ex& e) {
        if (e.nops() == 0) return 1;
        const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
        auto it = memo_.find(node);
        if (it != memo_.end()) return it->second.second;
        double b = 1;
        if (GiNaC::is_a<GiNaC::add>(e)) {
            b = 0;
            for (size_t i = 0; i < e.nops(); ++i) b = capped(b + (*this)(e.op(i)));
        } else if (GiNaC::is_a<GiNaC::mul>(e)) {
            for (size_t i = 0; i < e.nops(); ++i) b = capped(b * (*this)(e.op(i)));
        } else if (positive_integer_power(e)) {
            b = multisets((*this)(e.op(0)), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
        }
        // Anything else (a function call, a power with another exponent) is one
        // term: expand() leaves it whole.
        memo_.emplace(node, std::make_pair(e, b));
        return b;
    }

private:
    std::unordered_map<const GiNaC::basic*, std::pair<ex, double>> memo_;  // node -> (node, bound)
};

// The total degree of e as a polynomial in its atoms, and the atoms.
class Degree {
public:
    double operator()(const ex& e) {
        if (GiNaC::is_a<GiNaC::numeric>(e)) return 0;
        const bool sum = GiNaC::is_a<GiNaC::add>(e), product = GiNaC::is_a<GiNaC::mul>(e);
        if (!sum && !product && !positive_integer_power(e)) {
            atoms_.insert(e);
            return 1;
        }
        const GiNaC::basic* node = &GiNaC::ex_to<GiNaC::basic>(e);
        auto it = memo_.find(node);
        if (it != memo_.end()) return it->second.second;
        double d = 0;
        if (sum)
            for (size_t i = 0; i < e.nops(); ++i) d = std::max(d, (*this)(e.op(i)));
        else if (product)
            for (size_t i = 0; i < e.nops(); ++i) d = capped(d + (*this)(e.op(i)));
        else
            d = capped((*this)(e.op(0)) * GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
        memo_.emplace(node, std::make_pair(e, d));
        return d;
    }
    double atoms() const { return static_cast<double>(atoms_.size()); }

private:
    std::set<ex, GiNaC::ex_is_less> atoms_;
    std::unordered_map<const GiNaC::basic*, std::pair<ex, double>> memo_;
};

}  // namespace

std::string terms_text(double terms) {
    char buf[64];
    if (terms < 1e9) {
        std::string digits = std::to_string(static_cast<long long>(std::llround(terms)));
        for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<size_t>(i), ",");
        return digits;
    }
    std::snprintf(buf, sizeof buf, "%.1e", terms);
    return buf;
}

ExpressionTooLarge::ExpressionTooLarge(const std::string& stage, double terms)
    : std::runtime_error(stage + ": expanding one expression would give up to " + terms_text(terms) +
                         " terms (more than the " + terms_text(max_expanded_terms) + " allowed)") {}

double expanded_terms_bound(const ex& e) {
    const double multinomial = MultinomialBound()(e);
    if (multinomial <= max_input_terms) return multinomial;
    Degree degree;
    const double d = degree(e), v = degree.atoms();
    const double monomials = v == 0 ? 1 : whole(std::exp(std::lgamma(d + v + 1) - std::lgamma(d + 1) - std::lgamma(v + 1)));
    return std::max(1.0, std::min(multinomial, monomials));
}

ex bounded_expand(const ex& e, const char* stage) {
    const double terms = expanded_terms_bound(e);
    if (terms > max_expanded_terms) throw ExpressionTooLarge(stage, terms);
    return e.expand();
}

}  // namespace eomgen
