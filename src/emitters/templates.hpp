// The frames of the generated files (templates/*.in), embedded into the binary at
// build time (cmake/embed_template.cmake), so that eomgen needs no files at run
// time. Placeholders are written {{name}}; fill_template replaces them.
#pragma once

#include <map>
#include <string>

namespace eomgen {

/// templates/cpp_header.hpp.in
const char* cpp_header_template();
/// templates/regressor.hpp.in (the regressor's part of the C++ header, `--regressor`)
const char* regressor_template();
/// templates/base_regressor.hpp.in (the base parameters' part of the C++ header)
const char* base_regressor_template();
/// templates/adaptive_regressor.hpp.in (`--regressor --adaptive`)
const char* adaptive_regressor_template();
/// templates/latex_document.tex (the frame of `eomgen derive --latex`)
const char* latex_document_template();
/// templates/html_document.html (the frame of `eomgen derive --html`)
const char* html_document_template();

/// `text` with every {{key}} replaced by values.at(key); std::logic_error for a
/// placeholder without a value.
std::string fill_template(const std::string& text, const std::map<std::string, std::string>& values);

}  // namespace eomgen
