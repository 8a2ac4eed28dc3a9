// GiNaC expressions as double arithmetic in the languages eomgen generates code for
// (C++, C, Python, MATLAB/Octave), each described by an ExpressionSyntax.
//
// Numbers become double literals (the shortest decimal that reads back exactly),
// integer powers become products (x*x*x; x^-2 as a division by x*x), sums with
// negative terms subtractions, sqrt and other functions calls as the syntax names
// them. Symbols are written as the names the caller maps them to.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <string>

namespace eomgen {

using SymbolNames = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

/// How one target language writes calls; operators (+ - * /), parentheses and
/// double literals are the same in all of them.
struct ExpressionSyntax {
    std::string language;  // for error messages: "C++", "C", ...
    /// The call of the elementary function GiNaC names `name` (sin, cos, abs, exp, ...)
    /// with `args` (printed), e.g. "std::sin(x)".
    std::function<std::string(const std::string& name, const std::string& args)> call;
    /// sign(x) of the printed `x` as a primary expression (csgn(0) = 0, as in GiNaC).
    std::function<std::string(const std::string& x)> sign;
};

/// The text of `e` in `syntax`; every symbol in it must be in `names`
/// (std::invalid_argument otherwise).
std::string print_expression(const GiNaC::ex& e, const SymbolNames& names, const ExpressionSyntax& syntax);

/// A double literal: shortest round-tripping decimal, always with '.' or 'e'
/// (std::invalid_argument for a non-finite value, named by `language`).
std::string double_literal(double x, const std::string& language);

}  // namespace eomgen
