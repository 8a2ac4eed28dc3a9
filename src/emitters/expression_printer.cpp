#include "emitters/expression_printer.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "simplification/canonical_order.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

std::string double_literal(double x, const std::string& language) {
    if (!std::isfinite(x)) throw std::invalid_argument("cannot write a non-finite constant as " + language);
    return shortest_double_text(x);
}

namespace {

double to_double(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

bool is_negative_number(const ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real() &&
           GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
}

class Printer {
public:
    Printer(const SymbolNames& names, const ExpressionSyntax& syntax) : names_(names), syntax_(syntax) {}

    // Precedence levels of the result: 0 sum, 1 product, 2 primary.
    std::string print(const ex& e, int& level) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            level = 2;
            auto it = names_.find(e);
            if (it == names_.end())
                throw std::invalid_argument("generated code: no " + syntax_.language + " name for symbol " +
                                            GiNaC::ex_to<GiNaC::symbol>(e).get_name());
            return it->second;
        }
        if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
            const double v = to_double(e);
            level = v < 0 ? 0 : 2;
            return number(v);
        }
        if (GiNaC::is_a<GiNaC::add>(e)) return print_add(e, level);
        if (GiNaC::is_a<GiNaC::mul>(e)) return print_mul(e, level);
        if (GiNaC::is_a<GiNaC::power>(e)) {
            if (order_.needs_normalizing(e)) return print_product(order_.product(e), false, level);
            return print_power(e, level);
        }
        if (GiNaC::is_a<GiNaC::function>(e)) return print_function(e, level);
        throw std::invalid_argument("generated code: cannot write this expression as " + syntax_.language);
    }

private:
    std::string at_least(const ex& e, int wanted) {
        int level = 0;
        std::string s = print(e, level);
        return level >= wanted ? s : "(" + s + ")";
    }

    std::string print_add(const ex& e, int& level) {
        level = 0;
        std::string s;
        for (const ex& term : order_.operands(e)) {
            // A term with a negative coefficient is written as a subtraction.
            const bool negative = order_.sign(term) < 0;
            const std::string t = GiNaC::is_a<GiNaC::mul>(term) ? print_product(order_.product(term), true, level)
                                  : negative                      ? at_least(-term, 1)
                                                                  : at_least(term, 1);
            if (negative)
                s += (s.empty() ? "-" : " - ") + t;
            else
                s += (s.empty() ? "" : " + ") + t;
        }
        level = 0;
        return s;
    }

    std::string print_mul(const ex& e, int& level) { return print_product(order_.product(e), false, level); }

    // A product as CanonicalOrder writes it; `magnitude`: without its sign.
    std::string print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level) {
        level = 1;
        std::string numerator, denominator;
        int num_factors = 0;
        for (const ex& f : p.factors) {
            if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_integer() &&
                GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
                const ex positive = GiNaC::pow(f.op(0), -f.op(1));
                denominator += "/" + at_least(positive, 2);
                continue;
            }
            if (num_factors++) numerator += "*";
            numerator += at_least(f, 2);
        }
        std::string s;
        const bool negative = is_negative_number(p.coefficient);
        const ex magnitude = negative ? ex(-p.coefficient) : ex(p.coefficient);
        if (!magnitude.is_equal(1) || numerator.empty()) {
            s = number(to_double(magnitude));
            if (!numerator.empty()) s += "*" + numerator;
        } else {
            s = numerator;
        }
        s += denominator;
        if (negative && !magnitude_only) {
            s = "-" + s;
            level = 0;
        }
        return s;
    }

    std::string print_power(const ex& e, int& level) {
        const ex base = e.op(0), n = e.op(1);
        if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_integer()) {
            long k = GiNaC::ex_to<GiNaC::numeric>(n).to_long();
            const bool inverse = k < 0;
            if (inverse) k = -k;
            const std::string b = at_least(base, 2);
            std::string s = b;
            for (long i = 1; i < k; ++i) s += "*" + b;
            if (inverse) {
                level = 1;
                return "1.0/" + (k > 1 ? "(" + s + ")" : s);
            }
            level = k > 1 ? 1 : 2;
            return s;
        }
        level = 2;
        if (n.is_equal(GiNaC::numeric(1, 2))) return syntax_.call("sqrt", at_least(base, 0));
        if (n.is_equal(GiNaC::numeric(-1, 2))) {
            level = 1;
            return "1.0/" + syntax_.call("sqrt", at_least(base, 0));
        }
        return syntax_.call("pow", at_least(base, 0) + ", " + at_least(n, 0));
    }

    std::string print_function(const ex& e, int& level) {
        level = 2;
        if (GiNaC::is_a<GiNaC::fderivative>(e))  // would print as the function itself
            throw std::invalid_argument("generated code: cannot write an unevaluated derivative as " + syntax_.language);
        const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        // Coulomb friction's sign model.
        if (name == "csgn") return syntax_.sign(at_least(e.op(0), 0));
        std::string args;
        for (size_t i = 0; i < e.nops(); ++i) {
            if (i) args += ", ";
            args += at_least(e.op(i), 0);
        }
        return syntax_.call(name, args);
    }

    std::string number(double x) const { return double_literal(x, syntax_.language); }

    const SymbolNames& names_;
    const ExpressionSyntax& syntax_;
    CanonicalOrder order_;
};

}  // namespace

std::string print_expression(const ex& e, const SymbolNames& names, const ExpressionSyntax& syntax) {
    Printer p(names, syntax);
    int level = 0;
    return p.print(e, level);
}

}  // namespace eomgen
