// The outputs of a derivation, as text: the same bytes `eomgen derive` writes for
// the same model and options (docs/library-api.md).
#pragma once

#include <string>

#include "eomgen/options.hpp"
#include "eomgen/result.hpp"

namespace eomgen::api {

/// The optimized C++ header (`--cpp`, docs/generated-api.md). Throws Error for an
/// unknown parameter in options.bake or an invalid namespace.
std::string cpp_header(const Result& result, const CppOptions& options = {});

/// The JSON result (`--json`, docs/json-format.md).
std::string json(const Result& result);

/// The step-by-step derivation as a LaTeX document (`--latex`).
std::string latex(const Result& result);

/// The readable summary `eomgen derive` prints: M, H, G (and D) in the lecture's notation.
std::string summary(const Result& result);

}  // namespace eomgen::api
