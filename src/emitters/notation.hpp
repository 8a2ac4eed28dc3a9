// The lecture's compact notation, shared by the text summary and the LaTeX
// document: S1 = sin(theta1), C12 = cos(theta1 + theta2), terms collected by
// parameter, e.g. M11 = (m1/3 + m2)*L1^2 + m2*L2^2/3 + m2*L1*L2*C2.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "simplification/trig_products.hpp"

namespace eomgen {

/// A product of factors, as the lecture writes it: sign, rational number and
/// symbol powers in a fixed order, plus a trig abbreviation.
struct Factor {
    std::string name;   // symbol name, or an abbreviation such as C12, or a raw expression
    bool is_trig = false;
    GiNaC::ex base;     // the symbol or trig function
    long power = 1;
};

/// One printed group: number · (polynomial in the mass parameters, if more than one
/// term) · factors. e.g. (m1/3 + m2) · L1^2.
struct NotationTerm {
    GiNaC::numeric number = 1;                 // overall rational factor
    std::vector<std::pair<GiNaC::numeric, std::vector<Factor>>> grouped;  // the bracket, if any
    std::vector<Factor> factors;
};

class Notation {
public:
    explicit Notation(const Model& model);

    /// The terms of a (simplified) expression in lecture order.
    std::vector<NotationTerm> terms(const GiNaC::ex& e) const;

    /// Plain-text rendering (eomgen's summary): "(m1/3 + m2)*L1^2 + m2*L1*L2*C2".
    std::string text(const GiNaC::ex& e) const;

    /// The abbreviation of sin/cos of a sum of coordinates, or "" if none applies.
    std::string abbreviation(const GiNaC::ex& trig) const;
    /// Every abbreviation used so far with its meaning, e.g. {"C12", "cos(theta1+theta2)"}.
    const std::map<std::string, std::string>& legend() const { return legend_; }

    /// Rank of a symbol in printing order (parameters in file order, then q, q̇, q̈).
    int rank(const GiNaC::ex& symbol) const;
    bool is_mass_symbol(const GiNaC::ex& symbol) const;
    const Model& model() const { return model_; }

private:
    /// The steps of terms(): the printing order of factors (mass parameters, other
    /// parameters, trig abbreviations, velocities); a monomial in the velocities as
    /// sorted factors; a product of sines and cosines as abbreviated factors; and one
    /// coefficient's terms, grouped by their non-mass part.
    bool factor_less(const Factor& a, const Factor& b) const;
    std::vector<Factor> monomial_factors(const GiNaC::ex& monomial) const;
    std::vector<Factor> trig_factors(const ProductTerm& t) const;
    void add_coefficient_terms(const ProductTerm& t, const std::vector<Factor>& trig,
                               const std::vector<Factor>& monomial, std::vector<NotationTerm>& out) const;

    const Model& model_;
    std::map<std::string, int> rank_;
    std::vector<GiNaC::ex> mass_symbols_;
    std::vector<GiNaC::symbol> split_symbols_;  // q̇ and q̈
    AngleAtoms angles_;   // for products of sines and cosines (trig_products.hpp)
    bool spatial_ = false;  // more than one group of parallel revolute axes
    mutable std::map<std::string, std::string> legend_;
};

/// An abbreviation's meaning (a Notation::legend value such as "cos(theta1 + theta2)")
/// taken apart: sine or cosine of the sum of these coordinates.
struct AbbreviationMeaning {
    bool is_sin = false;
    std::vector<std::string> coordinates;
};
AbbreviationMeaning abbreviation_meaning(const std::string& meaning);

/// "1/3" etc. for the summary.
std::string rational_text(const GiNaC::numeric& n);

}  // namespace eomgen
