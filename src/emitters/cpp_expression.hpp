// GiNaC expressions as C++ arithmetic, for the generated headers (double or any
// scalar type that mixes with double; expression_printer.hpp): sqrt and other
// functions unqualified calls (sin(x), abs(x)) for which the caller declares
// `using std::sin;` ..., so that a scalar type's own overloads are found by
// argument-dependent lookup.
#pragma once

#include <set>
#include <string>

#include "emitters/expression_printer.hpp"

namespace eomgen {

/// The C++ way of writing calls; the names of the functions called are added to
/// `functions` when given.
ExpressionSyntax cpp_syntax(std::set<std::string>* functions = nullptr);

/// The C++ text of `e`; every symbol in it must be in `names`
/// (std::invalid_argument otherwise). The names of the functions it calls are added
/// to `functions` when given.
std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names, std::set<std::string>* functions = nullptr);

/// A double literal: shortest round-tripping decimal, always with '.' or 'e'.
std::string cpp_double(double x);

}  // namespace eomgen
