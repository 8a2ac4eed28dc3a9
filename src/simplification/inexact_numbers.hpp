// Floating-point model data (a CAD decimal through a rotation, an oblique axis
// normalized, cos 0.294) and the rounding they bring.
//
// GiNaC adds and multiplies floating-point numbers in its hash order, which varies
// from run to run: a sum that is zero in exact arithmetic comes out as 1e-19 in one
// run and -3e-19 in the next, and a coefficient can differ in its last digit. Two
// measures make the results the same in every run:
// - inexact numbers are carried at `working_digits` (40) significant digits, far
//   beyond the 16 of the double in which generated code computes, so that the last
//   printed digit never depends on the order of the arithmetic; and
// - what is left of an exact cancellation (rounding noise) is removed before
//   anything is counted, shared or written: a term with a floating-point
//   coefficient whose value is below 1e-25 of the largest term of its sum (some 15
//   orders of magnitude above the rounding of 40 digits, and as many below any
//   physical coefficient), terms that differ only in such digits merged, and a
//   merged coefficient below 1e-25 of the ones it came from dropped.
// A term's size is its value at a sample point (Magnitudes), not its coefficient:
// with exact and inexact data mixed, GiNaC writes sums such as
// 1e-5 (1e14 + ...)(1e13 + ...) - 8e21, whose first term is no noise, and sums whose
// every term is 1e-26 inside a product that scales them up again. So no threshold is
// absolute, and the sizes are values, not bounds (a bound of a sum over-estimates
// it by every cancellation below it).
// Every inexact number is written as the nearest double (see the emitters).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace eomgen {

inline constexpr long working_digits = 40;

/// e evaluated in floating point at working_digits (at least).
GiNaC::ex to_working_precision(const GiNaC::ex& e);

/// True for a floating-point (not exact rational) number.
bool is_inexact(const GiNaC::numeric& n);

/// True for a real number that the documents and the summary write as a decimal
/// (shortest_double_text of its double): a floating-point number, and an exact
/// decimal fraction beyond the short ones (denominator 2^a 5^b above 10^6, such as
/// 1889048421/500000000, a product of CAD decimals). Whether such a coefficient
/// comes out exact or floating depends on the order in which GiNaC combined exact
/// and floating-point terms, which varies from run to run (with_short_fractions
/// makes only the short ones exact); written alike, both give the same text. A
/// short fraction (1/2, 3/1000) stays a fraction.
bool written_as_decimal(const GiNaC::numeric& n);

/// The shortest decimal that reads back as the double nearest to x, always with a
/// '.' or an exponent (so that it stays a floating-point number when read back):
/// how every emitter writes an inexact number.
std::string shortest_double_text(double x);

/// Sizes for the noise thresholds: |e| at one fixed sample point, every symbol at a
/// value between 0.6 and 1.4 taken from its name unless given (a program's
/// temporaries are given the value of their definition), each distinct node
/// evaluated once. An estimate of scale: it only decides what is small beside what.
class Magnitudes {
public:
    void set(const GiNaC::symbol& s, double value);
    /// |value of e| (infinite when it cannot be evaluated).
    double of(const GiNaC::ex& e);
    /// The value of e at the sample point.
    double value(const GiNaC::ex& e);

private:
    // Symbols by identity (GiNaC copies a symbol into each expression it enters, so
    // node addresses do not identify it); other nodes by address, kept alive.
    std::map<GiNaC::ex, double, GiNaC::ex_is_less> symbols_;
    std::unordered_map<const GiNaC::basic*, std::pair<GiNaC::ex, double>> memo_;  // node -> (node, value)
};

/// es without rounding noise (see above), each distinct node rebuilt once so that
/// shared expressions stay shared; a result with floating-point numbers whose value
/// is below 1e-25 of the largest of es is 0. Exact expressions come back unchanged.
/// `magnitudes`: the values of the symbols that stand for others (a program's
/// temporaries); without it every symbol has its sample value.
std::vector<GiNaC::ex> without_rounding_noise(const std::vector<GiNaC::ex>& es, Magnitudes* magnitudes = nullptr);
GiNaC::ex without_rounding_noise(const GiNaC::ex& e, Magnitudes* magnitudes = nullptr);
/// es with every floating-point number that is a short fraction to within its
/// rounding (p/q, q ≤ 10⁶, |p| ≤ 10¹², within 1e-30 relative: 2.0, 0.5, 0.02, the results of
/// exact arithmetic carried out in floating point) written as that fraction. Whether
/// such a coefficient comes out exact or floating depends on the order in which
/// GiNaC combined exact and floating-point terms, which varies from run to run;
/// this makes it the same. A genuinely inexact value (sin 1.5707963268 =
/// 1 − 1.3e-23) is kept. Each distinct node is rebuilt once.
std::vector<GiNaC::ex> with_short_fractions(const std::vector<GiNaC::ex>& es);

/// The cheap part of it, for the intermediates of a recursion: terms below the
/// noise thresholds dropped, nothing rounded or merged.
GiNaC::ex without_tiny_terms(const GiNaC::ex& e, Magnitudes* magnitudes = nullptr);

}  // namespace eomgen
