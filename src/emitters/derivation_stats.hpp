// `eomgen derive --stats`: the derivation's phases and times, the sizes of M, H, G,
// tau, T and V as straight-line programs (shared subexpressions), and the operation
// counts of each generated C++ function.
#pragma once

#include <string>

#include "dynamics/equations.hpp"
#include "emitters/cpp_emitter.hpp"
#include "model/model.hpp"

namespace eomgen {

/// The header line, the times (`load_seconds`: reading the model) and the sizes.
std::string derivation_stats_text(const Model& model, const Dynamics& d, double load_seconds);

/// Operation counts and temporaries of the generated C++ functions, one a line.
std::string cpp_stats_text(const CppCode& code);

}  // namespace eomgen
