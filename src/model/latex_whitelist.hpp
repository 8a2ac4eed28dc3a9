// What a parameter's `latex:` name may contain: it is pasted into the
// LaTeX document, so a name such as \input{/etc/passwd} or \def\x{\x}\x would be
// run by pdflatex. Only math names are accepted: ASCII letters, digits, spaces,
// _ ^ { } ' , . ( ) [ ] + - * / | = with balanced braces, the spacing commands
// \, \; \! and \<space>, and the macros of latex_safe_macros().
#pragma once

#include <set>
#include <string>

namespace eomgen {

/// The macro names (without the backslash) a `latex:` name may use: Greek
/// letters, accents (\dot, \hat, \bar, \tilde, \vec, ...), fonts (\mathrm,
/// \mathbf, ...) and a few symbols (\prime, \ell, \partial, ...).
const std::set<std::string>& latex_safe_macros();

/// "" when `tex` is a safe math name, else why not, as a sentence fragment
/// ("uses \input, which is not allowed ...").
std::string latex_name_problem(const std::string& tex);

}  // namespace eomgen
