// Any expression as presentation MathML (for the --html document), operands in
// CanonicalOrder and each product in its written form like latex_syntax.hpp: the
// markup depends on the expression only. Fractions are <mfrac>, roots <msqrt>,
// powers <msup>, products joined by the invisible times (U+2062), functions
// applied with U+2061. Only numeric character references are used, so the markup
// is also valid XML.
#pragma once

#include <string>
#include <vector>

#include "emitters/infix_syntax.hpp"

namespace eomgen {

/// The expression as MathML content of one <mrow> (without the <math> element);
/// `name` gives the MathML of a symbol (mathml_identifier for a model's names).
class MathmlSyntax : public InfixSyntax {
public:
    using InfixSyntax::InfixSyntax;

protected:
    std::string digits(const std::string& text) const override;
    std::string pi() const override { return "<mi>&#x3C0;</mi>"; }
    std::string other_constant(const std::string& text) const override;
    std::string other(const std::string& text) const override;
    std::string fraction(const std::string& top, const std::string& bottom) const override;
    std::string root(const std::string& x) const override;
    std::string power(const std::string& base, const std::string& exponent) const override;
    std::string parenthesized(const std::string& x) const override;
    std::string apply_to_symbol(const std::string& f, const std::string& argument) const override;
    std::string apply(const std::string& f, const std::vector<std::string>& arguments) const override;
    std::string function_name(const std::string& f) const override;
    std::string minus(bool) const override { return "<mo>&#x2212;</mo>"; }
    std::string plus() const override { return "<mo>+</mo>"; }
    std::string times() const override { return "<mo>&#x2062;</mo>"; }  // invisible times
};

/// A model name as MathML: a Greek letter name as its letter (theta → θ, Omega → Ω),
/// trailing digits as a subscript (theta12 → θ with subscript 12), another
/// underscore part as a subscript (m_c), `_dot`/`_ddot` as one or two dots above
/// (theta1_dot → θ̇₁). Text is escaped.
std::string mathml_identifier(const std::string& name);

/// Escapes &, <, > and " for HTML/XML text.
std::string xml_escape(const std::string& text);

}  // namespace eomgen
