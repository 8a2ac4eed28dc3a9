// The generated C++ header (`eomgen derive --cpp FILE`, docs/generated-api.md).
//
// The frame (banner, includes, namespace, Parameters, signatures and their doc
// comments) is templates/cpp_header.hpp.in; this emitter fills in the bodies.
// Each body is the straight-line program the code plan chose for the function
// (planning/code_plan.hpp: the derivation with the fewest operations): common
// subexpressions of all the function's outputs shared, each sine and cosine
// computed once, integer powers as products, constants folded. The emitter skips
// zero entries, copies M's upper half from the lower, and says in a comment which
// derivation was used and what the others would have cost.
#pragma once

#include <string>
#include <vector>

#include "planning/code_plan.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// Per generated function: which derivation it was made from, and its size.
struct CppFunctionStats {
    std::string function;
    std::string formulation;
    OperationCount operations;
    long temporaries = 0;
};

struct CppCode {
    std::string text;
    std::vector<CppFunctionStats> functions;
};

/// Prints the header from the plan's chosen programs (planning/code_plan.hpp).
CppCode emit_cpp(const CodePlan& plan);

}  // namespace eomgen
