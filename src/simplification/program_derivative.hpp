// Derivatives of large shared expressions without unsharing them: the expressions
// become a straight-line program (cse.hpp) and are differentiated forward-mode,
// temporary by temporary (the chain rule through earlier temporaries), so each
// shared subexpression's derivative is formed once. GiNaC's ex::diff on a DAG
// instead walks it as a tree, which is exponential in the depth of a recursion
// (e.g. the Newton–Euler mass matrix, differentiated for the Christoffel symbols).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace eomgen {

/// result[k][o] = ∂ outputs[o] / ∂ variables[k], as shared (DAG) expressions.
std::vector<std::vector<GiNaC::ex>> differentiate_shared(const std::vector<GiNaC::ex>& outputs,
                                                         const std::vector<GiNaC::symbol>& variables);

}  // namespace eomgen
