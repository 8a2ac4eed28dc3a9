// Forward-mode derivatives two directions at a time. The tangents of a program
// along two variables (program_derivative.hpp) follow the same chain rule: the
// tangent of a temporary is Σ_t (∂def/∂t) dt + ∂def/∂v, with the same partials
// ∂def/∂t in both directions and only ∂def/∂v their own. So one value holds both:
// `lanes(a, b)` is the pair (a, b), a sum of pairs and a scalar times a pair are
// taken lane by lane, and the generated C++ keeps a pair in one 128-bit register
// (detail::lanes), where one instruction does the work of two.
//
// A pair's program: the primal temporaries as they are, then per pair of
// directions one temporary per primal temporary whose tangent is non-zero in
// either direction. Where a direction's tangent is 0, that lane is 0 (its terms
// add nothing), so a term c·dt of one direction alone needs no lanes(c, 0). Where
// the two partials differ (a term dropped as rounding noise in one), the term is
// lanes(c1, c2)·dt.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "simplification/cse.hpp"
#include "simplification/program_derivative.hpp"

namespace eomgen {

/// lanes(a, b): the pair of scalars (a, b) (never evaluated or differentiated).
DECLARE_FUNCTION_2P(lanes)

/// True for a call lanes(a, b).
bool is_lanes_call(const GiNaC::ex& e);

struct PairedProgram {
    /// Each lane's variable: directions[j] = (k1, k2), indices into the variables;
    /// k2 = -1 for a pair with one direction (its second lane 0). A variable in
    /// none has derivatives 0.
    std::vector<std::pair<int, int>> directions;
    /// The primal temporaries, then the pairs' tangents; outputs [j][o] = the pair
    /// (∂ p.outputs[o] / ∂ variables[k1], ∂ p.outputs[o] / ∂ variables[k2]). Every
    /// temporary that is a pair is a sum of terms c·t, t a pair, c scalar, and of
    /// lanes(...) calls.
    Program program;
};

/// Which directions share a value: greedily the two that have the most non-zero
/// tangents in common (q2 with q3, qd4 with qd5, ...), so that few lanes hold
/// zeros; a direction whose tangents are all 0 in no pair, one left over alone.
std::vector<std::pair<int, int>> pairing(const ForwardTangents& tangents);

/// The tangents of `p` (forward_tangents) two directions per value, paired by
/// pairing(); the tangents' notes get names d<name>_d<v1>_<v2>. None when a tangent is not linear in the earlier
/// tangents as this needs (a product of two tangents, a tangent inside a call).
std::optional<PairedProgram> pair_tangents(const Program& p, const std::vector<GiNaC::symbol>& variables,
                                           const ForwardTangents& tangents, const std::string& prefix);

/// The symbols of `p`'s temporaries that hold pairs: those defined by a lanes call
/// or by an expression that reads a pair, in order of definition.
GiNaC::exset paired_temporaries(const Program& p);

}  // namespace eomgen
