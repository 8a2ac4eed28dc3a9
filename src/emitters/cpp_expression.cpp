#include "emitters/cpp_expression.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "simplification/canonical_order.hpp"

namespace eomgen {

using GiNaC::ex;

std::string cpp_double(double x) {
    if (!std::isfinite(x)) throw std::invalid_argument("cannot write a non-finite constant as C++");
    if (x == 0) return "0.0";
    char buf[64];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

namespace {

double to_double(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

bool is_negative_number(const ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real() &&
           GiNaC::ex_to<GiNaC::numeric>(e).is_negative();
}

class Printer {
public:
    explicit Printer(const SymbolNames& names) : names_(names) {}

    // Precedence levels of the result: 0 sum, 1 product, 2 primary.
    std::string print(const ex& e, int& level) {
        if (GiNaC::is_a<GiNaC::symbol>(e)) {
            level = 2;
            auto it = names_.find(e);
            if (it == names_.end())
                throw std::invalid_argument("generated code: no C++ name for symbol " +
                                            GiNaC::ex_to<GiNaC::symbol>(e).get_name());
            return it->second;
        }
        if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
            const double v = to_double(e);
            level = v < 0 ? 0 : 2;
            return cpp_double(v);
        }
        if (GiNaC::is_a<GiNaC::add>(e)) return print_add(e, level);
        if (GiNaC::is_a<GiNaC::mul>(e)) return print_mul(e, level);
        if (GiNaC::is_a<GiNaC::power>(e)) return print_power(e, level);
        if (GiNaC::is_a<GiNaC::function>(e)) return print_function(e, level);
        throw std::invalid_argument("generated code: cannot write this expression as C++");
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
            // A negative numeric coefficient is written as a subtraction.
            ex coefficient = 1;
            if (is_negative_number(term)) {
                coefficient = term;
            } else if (GiNaC::is_a<GiNaC::mul>(term)) {
                for (size_t k = 0; k < term.nops(); ++k)
                    if (GiNaC::is_a<GiNaC::numeric>(term.op(k))) coefficient = term.op(k);
            }
            if (is_negative_number(coefficient)) {
                const ex positive = -term;
                s += (s.empty() ? "-" : " - ") + at_least(positive, 1);
            } else {
                if (!s.empty()) s += " + ";
                s += at_least(term, 1);
            }
        }
        return s;
    }

    std::string print_mul(const ex& e, int& level) {
        level = 1;
        ex coefficient = 1;
        std::string numerator, denominator;
        int num_factors = 0;
        for (const ex& f : order_.operands(e)) {
            if (GiNaC::is_a<GiNaC::numeric>(f)) {
                coefficient *= f;
                continue;
            }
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
        const bool negative = is_negative_number(coefficient);
        const ex magnitude = negative ? ex(-coefficient) : coefficient;
        if (!magnitude.is_equal(1) || numerator.empty()) {
            s = cpp_double(to_double(magnitude));
            if (!numerator.empty()) s += "*" + numerator;
        } else {
            s = numerator;
        }
        s += denominator;
        if (negative) {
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
        if (n.is_equal(GiNaC::numeric(1, 2))) return "std::sqrt(" + at_least(base, 0) + ")";
        if (n.is_equal(GiNaC::numeric(-1, 2))) {
            level = 1;
            return "1.0/std::sqrt(" + at_least(base, 0) + ")";
        }
        return "std::pow(" + at_least(base, 0) + ", " + at_least(n, 0) + ")";
    }

    std::string print_function(const ex& e, int& level) {
        level = 2;
        std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
        if (name == "abs") name = "fabs";
        if (name == "csgn") {
            // sign(x) without a branch (csgn(0) = 0, as in GiNaC): Coulomb friction's sign model.
            const std::string x = at_least(e.op(0), 0);
            return "(double((" + x + ") > 0) - double((" + x + ") < 0))";
        }
        std::string s = "std::" + name + "(";
        for (size_t i = 0; i < e.nops(); ++i) {
            if (i) s += ", ";
            s += at_least(e.op(i), 0);
        }
        return s + ")";
    }

    const SymbolNames& names_;
    CanonicalOrder order_;
};

}  // namespace

std::string cpp_expression(const ex& e, const SymbolNames& names) {
    Printer p(names);
    int level = 0;
    return p.print(e, level);
}

}  // namespace eomgen
