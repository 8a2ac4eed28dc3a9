// GiNaC expressions as C++ double arithmetic, for the generated headers.
//
// Numbers become double literals (the shortest decimal that reads back exactly),
// integer powers become products (x*x*x; x^-2 as a division by x*x), sums with
// negative terms subtractions, sqrt and other functions std:: calls. Symbols are
// written as the names the caller maps them to.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace eomgen {

using SymbolNames = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

/// The C++ text of `e`; every symbol in it must be in `names`
/// (std::invalid_argument otherwise).
std::string cpp_expression(const GiNaC::ex& e, const SymbolNames& names);

/// A double literal: shortest round-tripping decimal, always with '.' or 'e'.
std::string cpp_double(double x);

}  // namespace eomgen
