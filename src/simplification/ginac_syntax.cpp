#include "simplification/ginac_syntax.hpp"

#include <sstream>
#include <vector>

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_number(const ex& e) { return GiNaC::is_a<numeric>(e); }
const numeric& number(const ex& e) { return GiNaC::ex_to<numeric>(e); }
bool is_negative_real(const ex& e) { return is_number(e) && number(e).is_real() && number(e).is_negative(); }

// GiNaC's text, except for floating-point numbers: the double they stand for
// (inexact_numbers.hpp).
std::string gin(const ex& e) {
    if (is_number(e) && number(e).is_real() && is_inexact(number(e))) return shortest_double_text(number(e).to_double());
    std::ostringstream s;
    s << e;
    return s.str();
}

}  // namespace

std::string GinacSyntax::operator()(const ex& e) {
    int level = 0;
    return print(e, level);
}

std::string GinacSyntax::at_least(const ex& e, int level) {
    int l = 0;
    const std::string s = print(e, l);
    return l >= level ? s : "(" + s + ")";
}

std::string GinacSyntax::print(const ex& e, int& level) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        level = 3;
        return GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
        level = 3;
        return gin(e);
    }
    if (is_number(e)) {
        const numeric& n = number(e);
        // Non-negative integers and floats are primaries; fractions, negative and
        // complex numbers are parenthesized where a product or power needs it.
        if (n.is_real() && !n.is_negative() && (n.is_integer() || !n.is_rational()))
            level = 3;
        else if (n.is_real() && !n.is_negative())
            level = 1;  // p/q
        else
            level = 0;
        return gin(e);
    }
    if (GiNaC::is_a<GiNaC::add>(e)) return print_add(e, level);
    if (GiNaC::is_a<GiNaC::mul>(e)) return print_mul(e, level);
    if (GiNaC::is_a<GiNaC::power>(e) && order_.needs_normalizing(e)) return print_product(order_.product(e), false, level);
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const ex b = e.op(0), k = e.op(1);
        if (k.is_equal(GiNaC::numeric(1, 2))) {
            level = 3;
            return "sqrt(" + at_least(b, 0) + ")";
        }
        if (is_negative_real(k)) {
            level = 1;  // a quotient, as in a product
            return "1/" + at_least(GiNaC::pow(b, -k), 2);
        }
        level = 2;
        std::string exponent;
        if (is_number(k) && number(k).is_pos_integer())
            exponent = gin(k);
        else
            exponent = "(" + at_least(k, 0) + ")";
        return at_least(b, 3) + "^" + exponent;
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
        level = 3;
        std::string s = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
        for (size_t i = 0; i < e.nops(); ++i) s += (i ? "," : "") + at_least(e.op(i), 0);
        return s + ")";
    }
    level = 0;
    return gin(e);  // relations, lists: not produced by the derivations
}

std::string GinacSyntax::print_add(const ex& e, int& level) {
    std::string s;
    bool first = true;
    for (const ex& term : order_.operands(e)) {
        // A term with a negative coefficient is written as a subtraction.
        const bool negative = order_.sign(term) < 0;
        int l = 0;
        const std::string t = GiNaC::is_a<GiNaC::mul>(term) ? print_product(order_.product(term), true, l)
                                                            : at_least(negative ? ex(-term) : term, 1);
        if (negative)
            s += "-" + t;
        else
            s += (first ? "" : "+") + t;
        first = false;
    }
    level = 0;
    return s;
}

std::string GinacSyntax::print_mul(const ex& e, int& level) { return print_product(order_.product(e), false, level); }

std::string GinacSyntax::print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level) {
    const numeric& signed_c = p.coefficient;
    const bool negative = signed_c.is_real() && signed_c.is_negative();
    const numeric c = negative ? numeric(-signed_c) : signed_c;
    level = 1;
    // Numerator factors, then the denominator (negative exponents) after one '/'.
    std::vector<ex> num, den;
    for (const ex& f : p.factors) {
        if (GiNaC::is_a<GiNaC::power>(f) && is_negative_real(f.op(1)))
            den.push_back(GiNaC::pow(f.op(0), -f.op(1)));
        else
            num.push_back(f);
    }
    std::string s;
    if (c.is_rational() && !c.is_integer()) {
        const numeric pn = c.numer(), q = c.denom();
        if (!pn.is_equal(1) || num.empty()) s = gin(pn);
        den.insert(den.begin(), q);
    } else if (!c.is_equal(1) || num.empty()) {
        s = at_least(c, 2);
    }
    for (const ex& f : num) s += (s.empty() ? "" : "*") + at_least(f, 2);
    if (!den.empty()) {
        std::string d;
        for (const ex& f : den) d += (d.empty() ? "" : "*") + at_least(f, 2);
        s += "/" + (den.size() > 1 ? "(" + d + ")" : d);
    }
    if (negative && !magnitude_only) {
        level = 0;  // a leading minus: parenthesized inside products and powers
        return "-" + s;
    }
    return s;
}

std::string ginac_syntax(const ex& e) {
    CanonicalOrder order;
    return GinacSyntax(order)(e);
}

}  // namespace eomgen
