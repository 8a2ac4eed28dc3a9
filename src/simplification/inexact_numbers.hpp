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
// - what is left of an exact cancellation (rounding noise: a term whose
//   floating-point coefficient is below 1e-25 of the largest coefficient of its sum,
//   or a floating-point number below 1e-25 anywhere: some 15 orders of magnitude
//   above the rounding of 40 digits, and as many below any physical coefficient) is removed before anything is
//   counted, shared or written.
// Every inexact number is written as the nearest double (see the emitters).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace eomgen {

inline constexpr long working_digits = 40;

/// e evaluated in floating point at working_digits (at least).
GiNaC::ex to_working_precision(const GiNaC::ex& e);

/// True for a floating-point (not exact rational) number.
bool is_inexact(const GiNaC::numeric& n);

/// The shortest decimal that reads back as the double nearest to x, always with a
/// '.' or an exponent (so that it stays a floating-point number when read back):
/// how every emitter writes an inexact number.
std::string shortest_double_text(double x);

/// es without rounding noise (see above), each distinct node rebuilt once so that
/// shared expressions stay shared. Exact expressions come back unchanged.
std::vector<GiNaC::ex> without_rounding_noise(const std::vector<GiNaC::ex>& es);
GiNaC::ex without_rounding_noise(const GiNaC::ex& e);
/// The cheap part of it, for the intermediates of a recursion: terms below the
/// noise thresholds dropped, nothing rounded or merged.
GiNaC::ex without_tiny_terms(const GiNaC::ex& e);

}  // namespace eomgen
