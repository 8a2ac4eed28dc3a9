// Names that the generated C++ header cannot use: a model's name becomes
// a namespace, its parameters members of Parameters, its coordinates local
// variables. A C++ keyword, a macro of the C or C++ library or of the compiler
// (errno, EOF, M_PI, linux), a name reserved to the implementation or to eomgen
// (_Upper, a__b, _c0) or
// one the header itself uses (Eigen, std) would not compile, or would compile to
// something else; such names are refused where the model gives them.
#pragma once

#include <string>

#include "model/model.hpp"

namespace eomgen {

/// "" when `name` (an identifier) can name a parameter, a coordinate or the model in
/// the generated C++; else why not, as the end of a sentence ("is a C++ keyword").
std::string cpp_name_problem(const std::string& name);

/// "" when `ns` can name the generated header's namespace (NAME or NAME::NAME...,
/// each NAME an identifier that cpp_name_problem accepts, or `eom`); else why not,
/// as a whole message (`eomgen derive --namespace`).
std::string namespace_problem(const std::string& ns);

/// `wanted`, with underscores appended until no parameter or coordinate name is it
/// followed by digits only: a prefix for numbered temporaries (x0, x1, ...).
std::string temporary_prefix(const Model& model, const std::string& wanted);

}  // namespace eomgen
