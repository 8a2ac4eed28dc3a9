// The lecture's compact notation in LaTeX: the same terms as the text summary
// (Notation::terms: S_1, C_{12}, terms collected by parameter) rendered for TeX,
// with an estimated width per term so that long sums can be broken into aligned
// rows without overfull boxes.
//
// TeX names come from a parameter's `latex` key, else from its name:
//   theta1 -> \theta_{1}, L1 -> L_{1}, lc1 -> l_{c1}, Ixx2 -> I_{xx2}, mass -> \mathit{mass},
//   theta1_dot -> \dot{\theta}_{1}, theta1_ddot -> \ddot{\theta}_{1}.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "emitters/notation.hpp"
#include "model/model.hpp"
#include "simplification/canonical_order.hpp"

namespace eomgen {

/// The TeX name of a parameter, coordinate or velocity/acceleration name.
std::string latex_name(const Model& model, const std::string& name);

/// Rough width of TeX math in italic-letter units: commands count as one glyph,
/// grouping and accent commands as none, sub- and superscripts at 0.7.
double latex_width(const std::string& tex);

/// Escapes free text for a TeX paragraph (\ { } $ & # ^ _ % ~).
std::string latex_escape_text(const std::string& text);

/// One summand: its sign and its body (without the sign), and a rough width in
/// units of one italic letter, for line breaking.
struct LatexTerm {
    bool negative = false;
    std::string body;
    double width = 0;
};

class LatexNotation {
public:
    explicit LatexNotation(const Notation& notation);

    /// The summands of a (simplified) expression, in lecture order.
    std::vector<LatexTerm> terms(const GiNaC::ex& e) const;
    /// The whole expression on one line.
    std::string inline_math(const GiNaC::ex& e) const;
    /// Estimated width of inline_math(e).
    double width(const GiNaC::ex& e) const;
    /// The expression cut into rows of at most `row_width` units (a single term
    /// wider than that gets a row of its own); each row after the first starts with
    /// its sign.
    std::vector<std::string> rows(const GiNaC::ex& e, double row_width) const;
    /// Any expression as LaTeX with the model's TeX names, in structural order
    /// (for results that are not in the canonical form, e.g. a root formula).
    std::string expression_latex(const GiNaC::ex& e) const;

    const Notation& notation() const { return notation_; }
    /// TeX rendering of an abbreviation such as C12 -> C_{12}.
    static std::string abbreviation_latex(const std::string& abbreviation);

private:
    std::string factor_latex(const Factor& f, double& width) const;
    const Notation& notation_;
    mutable CanonicalOrder order_;  // memoized keys of what expression_latex printed
};

}  // namespace eomgen
