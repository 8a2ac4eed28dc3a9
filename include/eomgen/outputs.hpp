// The outputs of a derivation, as text: the same bytes `eomgen derive` writes for
// the same model and options (docs/library-api.md). The code outputs of one Result
// and one CppOptions share one plan of the generated programs, and the documents one
// document plan: asking for several costs little more than asking for one.
#pragma once

#include <string>

#include "eomgen/options.hpp"
#include "eomgen/result.hpp"

namespace eomgen::api {

/// The optimized C++ header (`--cpp`, docs/generated-api.md). Throws Error for an
/// unknown parameter in options.bake or an invalid namespace.
std::string cpp_header(const Result& result, const CppOptions& options = {});

/// The C99 header (`--c`, docs/generated-c.md), the NumPy module (`--python`,
/// docs/generated-python.md) and the MATLAB / GNU Octave file (`--matlab`,
/// docs/generated-matlab.md) whose main function is `function_name` ("" = the
/// model's name, or eom_NAME where that is no MATLAB name).
std::string c_header(const Result& result, const CppOptions& options = {});
std::string python_module(const Result& result, const CppOptions& options = {});
std::string matlab_file(const Result& result, const std::string& function_name = "", const CppOptions& options = {});

/// The JSON result (`--json`, docs/json-format.md).
std::string json(const Result& result);

/// The step-by-step derivation as a LaTeX document (`--latex`), the same compiled
/// by pdflatex (`--pdf`: the PDF file's bytes), and as one HTML page (`--html`).
std::string latex(const Result& result);
std::string pdf(const Result& result);
std::string html(const Result& result);

/// The readable summary `eomgen derive` prints: M, H, G (and D) in the lecture's
/// notation, then the linearization and the regressor when they were derived.
std::string summary(const Result& result);

/// With Method::Both: the report of whether the two derivations agree (what
/// `eomgen derive --method both` prints); "" otherwise.
std::string agreement(const Result& result);

/// What `eomgen derive --stats` prints on stderr: times, sizes and the operation
/// counts of every generated function (for the header `options` makes).
std::string stats(const Result& result, const CppOptions& options = {});

}  // namespace eomgen::api
