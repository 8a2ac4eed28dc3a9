// GiNaC expressions as C++ double arithmetic, for the generated headers
// (expression_printer.hpp): functions as std:: calls (std::sin, std::fabs, ...).
#pragma once

#include <string>

#include "emitters/expression_printer.hpp"

namespace eomgen {

/// The C++ way of writing calls.
const ExpressionSyntax& cpp_syntax();

/// The C++ text of `e`; every symbol in it must be in `names`
/// (std::invalid_argument otherwise).
std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names);

/// A double literal: shortest round-tripping decimal, always with '.' or 'e'.
std::string cpp_double(double x);

}  // namespace eomgen
