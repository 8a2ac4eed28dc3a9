// Any expression as LaTeX math (infix_syntax.hpp: operands in CanonicalOrder, so
// that the text depends on the expression only, never on GiNaC's hash order, which
// GiNaC's own LaTeX printer follows). Used for what the lecture notation
// (latex_notation.hpp) does not cover: trig arguments, bases that are sums,
// equilibrium points and root formulas.
#pragma once

#include "emitters/infix_syntax.hpp"

namespace eomgen {

class LatexSyntax : public InfixSyntax {
public:
    /// `name`: the TeX of a symbol.
    using InfixSyntax::InfixSyntax;

protected:
    std::string digits(const std::string& text) const override { return text; }
    std::string pi() const override { return "\\pi"; }
    std::string other_constant(const std::string& text) const override { return text; }
    std::string other(const std::string& text) const override { return text; }
    std::string fraction(const std::string& top, const std::string& bottom) const override {
        return "\\frac{" + top + "}{" + bottom + "}";
    }
    std::string root(const std::string& x) const override { return "\\sqrt{" + x + "}"; }
    std::string power(const std::string& base, const std::string& exponent) const override {
        return base + "^{" + exponent + "}";
    }
    std::string parenthesized(const std::string& x) const override { return "\\left(" + x + "\\right)"; }
    std::string apply_to_symbol(const std::string& f, const std::string& argument) const override {
        return f + " " + argument;
    }
    std::string apply(const std::string& f, const std::vector<std::string>& arguments) const override;
    std::string function_name(const std::string& f) const override;
    std::string minus(bool first) const override { return first ? "-" : " - "; }
    std::string plus() const override { return " + "; }
    std::string times() const override { return " "; }
};

}  // namespace eomgen
