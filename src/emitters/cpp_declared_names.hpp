// The names a C++ header template declares in its own namespace (functions, types,
// aliases, constants), read from the template itself: the generated header must not
// give a model's coordinate a local name that hides one of them. A coordinate named
// like one is read as q[i] instead (cpp_emitter.cpp).
#pragma once

#include <set>
#include <string>

namespace eomgen {

/// The identifiers declared at the outermost namespace level of `text` (its top level
/// when it opens no namespace: a fragment for another header's namespace) (a template:
/// `{{placeholders}}` are blanks; comments, strings and character literals are
/// skipped; nested namespaces such as `detail` contribute their name only, since
/// their members are named qualified).
std::set<std::string> cpp_declared_names(const std::string& text);

}  // namespace eomgen
