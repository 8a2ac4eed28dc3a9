// The one printer behind latex_syntax.hpp and mathml_syntax.hpp: any expression in
// written mathematical form, operands in CanonicalOrder and each product in its
// written form (CanonicalOrder::product), so that the text depends on the
// expression only, never on GiNaC's hash order. Sums with their signs, products as
// one fraction (numerator factors over denominator factors), x^(1/2) as a root,
// x^(-k) as 1/x^k, parentheses only where precedence needs them. A subclass gives
// the markup of each piece.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

#include "simplification/canonical_order.hpp"

namespace eomgen {

class InfixSyntax {
public:
    /// `name`: the markup of a symbol.
    InfixSyntax(CanonicalOrder& order, std::function<std::string(const GiNaC::symbol&)> name)
        : order_(order), name_(std::move(name)) {}
    virtual ~InfixSyntax() = default;
    std::string operator()(const GiNaC::ex& e);

protected:
    /// GiNaC's text of a number (the shortest round-trip text of an inexact one).
    static std::string number_text(const GiNaC::ex& e);
    // The markup of the pieces.
    virtual std::string digits(const std::string& text) const = 0;      // an integer, a decimal
    virtual std::string pi() const = 0;
    virtual std::string other_constant(const std::string& text) const = 0;
    virtual std::string other(const std::string& text) const = 0;       // not produced by the derivations
    virtual std::string fraction(const std::string& top, const std::string& bottom) const = 0;
    virtual std::string root(const std::string& x) const = 0;
    virtual std::string power(const std::string& base, const std::string& exponent) const = 0;
    virtual std::string parenthesized(const std::string& x) const = 0;
    /// f applied to a symbol (no parentheses), and to any arguments.
    virtual std::string apply_to_symbol(const std::string& f, const std::string& argument) const = 0;
    virtual std::string apply(const std::string& f, const std::vector<std::string>& arguments) const = 0;
    virtual std::string function_name(const std::string& f) const = 0;
    /// The sign before a term (`first`: the sum's first term).
    virtual std::string minus(bool first) const = 0;
    virtual std::string plus() const = 0;
    virtual std::string times() const = 0;

private:
    // Precedence of the text returned: 0 sum, 1 product, 2 power, 3 primary.
    std::string print(const GiNaC::ex& e, int& level);
    std::string at_least(const GiNaC::ex& e, int level);
    std::string print_add(const GiNaC::ex& e);
    std::string print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level);
    std::string number(const GiNaC::numeric& n, int& level);
    CanonicalOrder& order_;
    std::function<std::string(const GiNaC::symbol&)> name_;
};

}  // namespace eomgen
