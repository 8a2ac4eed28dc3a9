// Expressions written in GiNaC's input syntax (`^` for powers, sin, cos, sqrt,
// Pi), the form of the JSON result and of the summary, in an order that depends on
// the expression's structure only.
//
// GiNaC's own printer writes the operands of sums and products in its internal
// order, which follows hash values seeded by addresses and by the order in which
// symbols were created: the same result would print differently from run to run,
// and differently when other outputs were requested first. This printer orders
// them by CanonicalOrder (symbols by name, numbers by value, sums and products by
// their operands), so the same expression always gives the same text, and GiNaC's
// parser reads it back as the same expression.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "simplification/canonical_order.hpp"

namespace eomgen {

class GinacSyntax {
public:
    /// `order` may be shared between calls (its keys are memoized by node).
    explicit GinacSyntax(CanonicalOrder& order) : order_(order) {}
    std::string operator()(const GiNaC::ex& e);

private:
    // Precedence of the text returned: 0 sum, 1 product or quotient, 2 power, 3 primary.
    std::string print(const GiNaC::ex& e, int& level);
    std::string at_least(const GiNaC::ex& e, int level);
    std::string print_add(const GiNaC::ex& e, int& level);
    std::string print_mul(const GiNaC::ex& e, int& level);
    std::string print_product(const CanonicalOrder::Product& p, bool magnitude_only, int& level);
    CanonicalOrder& order_;
};

/// One-off: GinacSyntax with an order of its own.
std::string ginac_syntax(const GiNaC::ex& e);

}  // namespace eomgen
