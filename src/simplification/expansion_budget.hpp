// A bound on expansion: GiNaC's expand() of a product of sums, or of an integer
// power of a sum, writes out every term, and a short formula can stand for an
// astronomical number of them (((a + b)^3 + c)^3 + d)^3)^3 is a polynomial of
// degree 81, about two million terms, which a mass matrix then squares). Every
// expansion of the derivation, the simplification and the emitters goes through
// bounded_expand, which first bounds the number of terms the expansion can have and
// refuses, with the stage named, one beyond `max_expanded_terms`, instead of running
// until memory ends. Model input is checked earlier and more tightly
// (`max_input_terms`, model/expression.cpp), so that the error points at the formula.
//
// The bound of an expression e, in terms, is the smaller of
// - the multinomial count: a symbol, number or function call is 1 term, a sum the
//   sum of its terms' bounds, a product the product of its factors', and a power
//   s^n (n a positive integer) of a bound of k terms C(k + n − 1, n), the number of
//   products of n of them; and
// - the number of monomials of e's total degree D in its v distinct atoms
//   (symbols and function calls): C(D + v, v);
// both upper bounds of the terms expand() gives. The second is computed only when
// the first is beyond the limit (it walks the whole expression).
#pragma once

#include <ginac/ginac.h>

#include <stdexcept>
#include <string>

namespace eomgen {

/// Expansions beyond this many terms (the bound above) are refused: some 1 GB of
/// GiNaC terms, minutes of work, and far beyond any mechanism's equations.
inline constexpr double max_expanded_terms = 5e6;

/// A formula of the model may expand to at most this many terms: the largest
/// physical input (a product of a few sums of lengths) has a few dozen.
inline constexpr double max_input_terms = 1e4;

/// A canonical trigonometric form (trig_canonical.hpp) may multiply out at most
/// this many pairs of terms for one expression, even where no budget was asked for
/// (--simplify always): 35 times what the PUMA 560's largest needs.
inline constexpr double max_canonical_work = 2e8;

/// Work past one of the limits. what(): "STAGE: expanding one expression would give
/// up to N terms (more than the 5,000,000 allowed)", or the message given.
class ExpressionTooLarge : public std::runtime_error {
public:
    ExpressionTooLarge(const std::string& stage, double terms);
    explicit ExpressionTooLarge(const std::string& message) : std::runtime_error(message) {}
};

/// An upper bound of the number of terms of e.expand() (see above); at least 1, and
/// saturating at 1e300.
double expanded_terms_bound(const GiNaC::ex& e);

/// e.expand(), or ExpressionTooLarge naming `stage` ("the mass matrix") when the
/// bound is beyond max_expanded_terms.
GiNaC::ex bounded_expand(const GiNaC::ex& e, const char* stage);

/// "2,000,000" or "3.2e+11": a term count as the messages write it.
std::string terms_text(double terms);

}  // namespace eomgen
