// Derivatives of large shared expressions without unsharing them: the expressions
// become a straight-line program (cse.hpp) and are differentiated forward-mode,
// temporary by temporary (the chain rule through earlier temporaries), so each
// shared subexpression's derivative is formed once. GiNaC's ex::diff on a DAG
// instead walks it as a tree, which is exponential in the depth of a recursion
// (e.g. the Newton–Euler mass matrix, differentiated for the Christoffel symbols).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

/// The forward-mode tangents of a program along each variable, before they are put
/// together (differentiate_program writes them as one scalar program;
/// paired_derivative.hpp two directions per value).
struct ForwardTangents {
    struct Direction {
        /// tangent[i]: d p.temps[i] (its symbol and its definition over p's
        /// temporaries and the earlier tangent symbols of this direction), absent
        /// where it is 0.
        std::vector<std::optional<std::pair<GiNaC::symbol, GiNaC::ex>>> tangent;
        std::vector<GiNaC::ex> outputs;  // d p.outputs[o]
    };
    std::vector<Direction> directions;  // one per variable
};
/// The tangents, each noise-free (inexact_numbers.hpp) as it is formed; their symbols
/// are prefix + a number, numbered from p.temps.size() across the directions.
ForwardTangents forward_tangents(const Program& p, const std::vector<GiNaC::symbol>& variables,
                                 const std::string& prefix);

/// Forward-mode differentiation of a straight-line program, kept as a program: the
/// result has the temporaries of `p`, then one derivative temporary per temporary
/// and variable (where non-zero), and outputs ordered [k][o] = ∂ p.outputs[o] / ∂
/// variables[k] (variable-major). Nothing is inlined, so it stays the size of a
/// few copies of `p`.
Program differentiate_program(const Program& p, const std::vector<GiNaC::symbol>& variables,
                              const std::string& prefix = "__dd");
/// The same from tangents already formed (forward_tangents(p, variables, ...)).
Program differentiate_program(const Program& p, const std::vector<GiNaC::symbol>& variables,
                              const ForwardTangents& tangents);

/// e with every derivative of csgn (GiNaC's D[0](csgn)(x)) as 0: the sign model of
/// Coulomb friction, whose derivative is 0 wherever the sign is defined.
GiNaC::ex without_sign_derivatives(const GiNaC::ex& e);

/// result[k][o] = ∂ outputs[o] / ∂ variables[k], as shared (DAG) expressions.
std::vector<std::vector<GiNaC::ex>> differentiate_shared(const std::vector<GiNaC::ex>& outputs,
                                                         const std::vector<GiNaC::symbol>& variables);

}  // namespace eomgen
