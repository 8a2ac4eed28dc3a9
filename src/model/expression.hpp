// Scalar expressions of the model file: numbers or formulas over the parameters
// (docs/model-file.md: + - * / ^, parentheses, pi, sin cos tan sqrt exp).
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "model/model.hpp"

namespace eomgen {

/// Parses `text` with the symbols of `table` only. Decimal literals become exact
/// rationals (0.15 -> 3/20), so that symbolic results cancel exactly; `pi` is π.
/// Throws ModelError at `where` for syntax errors, unknown names or functions.
GiNaC::ex parse_expression(const std::string& text, const GiNaC::symtab& table,
                           const SourceLocation& where);

/// Before `e` is evaluated exactly at `values` (GiNaC computes a power of exact
/// numbers in full: 7^(l^-115) at l = 1/2 is 7^(2^115)): throws ModelError at
/// `where` (naming `text`) when a power's exponent there is beyond the size
/// parse_expression allows for a numeric one, or an exact base raised to it would
/// be too large to compute.
void check_powers_at(const GiNaC::ex& e, const GiNaC::exmap& values, const SourceLocation& where,
                     const std::string& text);

/// The value of a closed (symbol-free) expression as a double; throws ModelError
/// when it still has symbols or is not a finite real number.
double numeric_value(const GiNaC::ex& e, const SourceLocation& where, const std::string& what);

/// True for [A-Za-z_][A-Za-z0-9_]*.
bool is_identifier(const std::string& s);

}  // namespace eomgen
