// GiNaC expressions as C++ arithmetic, for the generated headers (double or any
// scalar type that mixes with double).
//
// Numbers become double literals (the shortest decimal that reads back exactly),
// integer powers become products (x*x*x; x^-2 as a division by x*x), sums with
// negative terms subtractions, sqrt and other functions unqualified calls (sin(x),
// abs(x)) for which the caller declares `using std::sin;` ..., so that a scalar
// type's own overloads are found by argument-dependent lookup. Symbols are written
// as the names the caller maps them to.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <set>
#include <string>

namespace eomgen {

using SymbolNames = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

/// The C++ text of `e`; every symbol in it must be in `names`
/// (std::invalid_argument otherwise). The names of the functions it calls are added
/// to `functions` when given.
std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names, std::set<std::string>* functions = nullptr);

/// A double literal: shortest round-tripping decimal, always with '.' or 'e'.
std::string cpp_double(double x);

}  // namespace eomgen
