#include "emitters/latex_syntax.hpp"

#include <sstream>
#include <vector>

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool is_negative_real(const ex& e) {
    return GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_real() && GiNaC::ex_to<numeric>(e).is_negative();
}

std::string text(const ex& e) {
    if (GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_real() && is_inexact(GiNaC::ex_to<numeric>(e)))
        return shortest_double_text(GiNaC::ex_to<numeric>(e).to_double());
    std::ostringstream s;
    s << e;
    return s.str();
}

std::string function_name(const std::string& f) {
    if (f == "sin" || f == "cos" || f == "tan" || f == "exp" || f == "log") return "\\" + f;
    if (f == "abs") return "\\operatorname{abs}";
    if (f == "csgn") return "\\operatorname{sgn}";
    return "\\operatorname{" + f + "}";
}

}  // namespace

std::string LatexSyntax::operator()(const ex& e) {
    int level = 0;
    return print(e, level);
}

std::string LatexSyntax::at_least(const ex& e, int level) {
    int l = 0;
    const std::string s = print(e, l);
    return l >= level ? s : "\\left(" + s + "\\right)";
}

std::string LatexSyntax::number(const numeric& n, int& level) {
    if (!n.is_real()) {
        level = 0;
        return text(n);
    }
    if (n.is_negative()) {
        int l = 0;
        const std::string s = number(-n, l);
        level = 0;
        return "-" + s;
    }
    if (n.is_integer() || !n.is_rational()) {
        level = 3;
        return text(n);
    }
    level = 3;
    return "\\frac{" + text(n.numer()) + "}{" + text(n.denom()) + "}";
}

std::string LatexSyntax::print(const ex& e, int& level) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        level = 3;
        return name_(GiNaC::ex_to<GiNaC::symbol>(e));
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
        level = 3;
        return e.is_equal(GiNaC::Pi) ? "\\pi" : text(e);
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
        if (k.is_equal(numeric(1, 2))) {
            level = 3;
            return "\\sqrt{" + at_least(b, 0) + "}";
        }
        if (is_negative_real(k)) {
            level = 3;
            return "\\frac{1}{" + at_least(GiNaC::pow(b, -k), 0) + "}";
        }
        level = 2;
        return at_least(b, 3) + "^{" + at_least(k, 0) + "}";
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
        level = 3;
        std::string s = function_name(GiNaC::ex_to<GiNaC::function>(e).get_name());
        if (e.nops() == 1 && GiNaC::is_a<GiNaC::symbol>(e.op(0))) return s + " " + at_least(e.op(0), 0);
        s += "\\left(";
        for (size_t i = 0; i < e.nops(); ++i) s += (i ? ", " : "") + at_least(e.op(i), 0);
        return s + "\\right)";
    }
    level = 0;
    return text(e);  // relations, lists: not produced by the derivations
}

std::string LatexSyntax::print_add(const ex& e) {
    std::string s;
    for (const ex& term : order_.operands(e)) {
        const bool negative = order_.sign(term) < 0;
        int l = 0;
        const std::string t = GiNaC::is_a<GiNaC::mul>(term) ? print_product(order_.product(term), true, l)
                                                            : at_least(negative ? ex(-term) : term, 1);
        if (negative)
            s += (s.empty() ? "-" : " - ") + t;
        else
            s += (s.empty() ? "" : " + ") + t;
    }
    return s;
}

std::string LatexSyntax::print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level) {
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
    if (c.is_rational() && !c.is_integer()) {
        if (!c.numer().is_equal(1)) top = text(c.numer());
        bottom = text(c.denom());
    } else if (!c.is_equal(1)) {
        int l = 0;
        top = number(c, l);
    }
    for (const auto& f : num) top += (top.empty() ? "" : " ") + f;
    for (const auto& f : den) bottom += (bottom.empty() ? "" : " ") + f;
    if (top.empty()) top = "1";
    std::string s = bottom.empty() ? top : "\\frac{" + top + "}{" + bottom + "}";
    level = 1;
    if (negative && !magnitude_only) {
        level = 0;
        s = "-" + s;
    }
    return s;
}

}  // namespace eomgen
