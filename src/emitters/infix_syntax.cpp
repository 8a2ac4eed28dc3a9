#include "emitters/infix_syntax.hpp"

#include <sstream>

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_negative_real(const ex& e) {
    return GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_real() && GiNaC::ex_to<numeric>(e).is_negative();
}

}  // namespace

std::string InfixSyntax::number_text(const ex& e) {
    if (GiNaC::is_a<numeric>(e) && written_as_decimal(GiNaC::ex_to<numeric>(e)))
        return shortest_double_text(GiNaC::ex_to<numeric>(e).to_double());
    std::ostringstream s;
    s << e;
    return s.str();
}

std::string InfixSyntax::operator()(const ex& e) {
    int level = 0;
    return print(e, level);
}

std::string InfixSyntax::at_least(const ex& e, int level) {
    int l = 0;
    const std::string s = print(e, l);
    return l >= level ? s : parenthesized(s);
}

std::string InfixSyntax::number(const numeric& n, int& level) {
    if (!n.is_real()) {
        level = 0;
        return digits(number_text(n));
    }
    if (n.is_negative()) {
        int l = 0;
        const std::string s = number(-n, l);
        level = 0;
        return minus(true) + s;
    }
    level = 3;
    if (n.is_integer() || written_as_decimal(n)) return digits(number_text(n));
    return fraction(digits(number_text(n.numer())), digits(number_text(n.denom())));
}

std::string InfixSyntax::print(const ex& e, int& level) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        level = 3;
        return name_(GiNaC::ex_to<GiNaC::symbol>(e));
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
        level = 3;
        return e.is_equal(GiNaC::Pi) ? pi() : other_constant(number_text(e));
    }
    if (GiNaC::is_a<numeric>(e)) return number(GiNaC::ex_to<numeric>(e), level);
    if (GiNaC::is_a<GiNaC::add>(e)) {
        level = 0;
        return print_add(e);
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) return print_product(order_.product(e), false, level);
    if (GiNaC::is_a<GiNaC::power>(e) && order_.needs_normalizing(e)) return print_product(order_.product(e), false, level);
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const ex b = e.op(0), k = e.op(1);
        level = 3;
        if (k.is_equal(numeric(1, 2))) return root(at_least(b, 0));
        if (is_negative_real(k)) return fraction(digits("1"), at_least(GiNaC::pow(b, -k), 0));
        level = 2;
        return power(at_least(b, 3), at_least(k, 0));
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
        level = 3;
        const std::string f = function_name(GiNaC::ex_to<GiNaC::function>(e).get_name());
        if (e.nops() == 1 && GiNaC::is_a<GiNaC::symbol>(e.op(0))) return apply_to_symbol(f, at_least(e.op(0), 0));
        std::vector<std::string> arguments;
        for (size_t i = 0; i < e.nops(); ++i) arguments.push_back(at_least(e.op(i), 0));
        return apply(f, arguments);
    }
    level = 0;
    return other(number_text(e));  // relations, lists: not produced by the derivations
}

std::string InfixSyntax::print_add(const ex& e) {
    std::string s;
    for (const ex& term : order_.operands(e)) {
        const bool negative = order_.sign(term) < 0;
        int l = 0;
        const std::string t = GiNaC::is_a<GiNaC::mul>(term) ? print_product(order_.product(term), true, l)
                                                            : at_least(negative ? ex(-term) : term, 1);
        if (negative)
            s += minus(s.empty()) + t;
        else
            s += (s.empty() ? "" : plus()) + t;
    }
    return s;
}

std::string InfixSyntax::print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level) {
    const bool negative = p.coefficient.is_real() && p.coefficient.is_negative();
    const numeric c = negative ? numeric(-p.coefficient) : p.coefficient;
    std::vector<std::string> num, den;
    for (const ex& f : p.factors) {
        if (GiNaC::is_a<GiNaC::power>(f) && is_negative_real(f.op(1)))
            den.push_back(at_least(GiNaC::pow(f.op(0), -f.op(1)), 1));
        else
            num.push_back(at_least(f, 2));
    }
    std::string top, bottom;
    if (c.is_rational() && !c.is_integer() && !written_as_decimal(c)) {
        if (!c.numer().is_equal(1)) top = digits(number_text(c.numer()));
        bottom = digits(number_text(c.denom()));
    } else if (!c.is_equal(1)) {
        int l = 0;
        top = number(c, l);
    }
    for (const auto& f : num) top += (top.empty() ? "" : times()) + f;
    for (const auto& f : den) bottom += (bottom.empty() ? "" : times()) + f;
    if (top.empty()) top = digits("1");
    std::string s = bottom.empty() ? top : fraction(top, bottom);
    level = 1;
    if (negative && !magnitude_only) {
        level = 0;
        s = minus(true) + s;
    }
    return s;
}

}  // namespace eomgen
