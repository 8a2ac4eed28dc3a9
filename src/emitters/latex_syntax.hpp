// Any expression as LaTeX math, operands in CanonicalOrder and each product in its
// written form (CanonicalOrder::product), so that the text depends on the
// expression only, never on GiNaC's hash order (whose LaTeX printer follows it).
// Used for what the lecture notation (latex_notation.hpp) does not cover: trig
// arguments, bases that are sums, equilibrium points and root formulas.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>

#include "simplification/canonical_order.hpp"

namespace eomgen {

class LatexSyntax {
public:
    /// `name`: the TeX of a symbol.
    LatexSyntax(CanonicalOrder& order, std::function<std::string(const GiNaC::symbol&)> name)
        : order_(order), name_(std::move(name)) {}
    std::string operator()(const GiNaC::ex& e);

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
