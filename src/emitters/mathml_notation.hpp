// The lecture's compact notation in MathML, for the --html document: the same
// terms as the LaTeX document and the text summary (Notation::terms: S1, C12,
// terms collected by parameter, in the Notation's order), each factor a MathML
// identifier (mathml_identifier), products joined by the invisible times.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "emitters/notation.hpp"
#include "simplification/canonical_order.hpp"

namespace eomgen {

class MathmlNotation {
public:
    explicit MathmlNotation(const Notation& notation) : notation_(notation) {}

    /// A (simplified) expression in lecture notation: the content of one <mrow>.
    std::string terms(const GiNaC::ex& e) const;
    /// Any expression in structural order (mathml_syntax.hpp), for what the lecture
    /// notation does not cover (trig arguments, equilibrium points, root formulas).
    std::string expression(const GiNaC::ex& e) const;
    /// The abbreviation C12 as C with subscript 12.
    static std::string abbreviation(const std::string& abbreviation);

    const Notation& notation() const { return notation_; }

private:
    std::string factor(const Factor& f) const;
    std::string product(const GiNaC::numeric& magnitude, const std::vector<std::string>& factors) const;
    const Notation& notation_;
    mutable CanonicalOrder order_;
};

}  // namespace eomgen
