// The presentation form of a trigonometric polynomial for spatial mechanisms:
// products of sines and cosines, as textbooks write them.
//
// The canonical form (trig_canonical.hpp) is a Fourier series: M11 of the Furuta
// pendulum comes out as m2 L2²/6 − m2 L2² cos(2θ2)/6 and a position of a spatial
// arm as a2 cos(θ1 + θ2)/2 + a2 cos(θ1 − θ2)/2, where the book writes
// (m2 L2²/3) S2² and a2 C1 C2. Here every frequency is rewritten over angle atoms:
// for each revolute coordinate the sum of the angles from the root of its group of
// parallel axes (parallel_axes.hpp) to it (θ2, θ2 + θ3 for PUMA's shoulder and
// elbow), the only sums with a geometric meaning. cos and sin of an integer
// combination of atoms are expanded into a polynomial in their sines and cosines,
// and S² + C² = 1 is used, atom by atom, in the direction that leaves fewer terms.
// The canonical form stays the judge of equality; this is only how it is printed.
#pragma once

#include <optional>
#include <vector>

#include "simplification/trig_canonical.hpp"

namespace eomgen {

/// The angles: coordinate symbols, and per coordinate the coordinate whose atom it
/// adds to (parallel axes), -1 for a group root; `angle` false for a coordinate that
/// is not an angle (prismatic).
struct AngleAtoms {
    std::vector<GiNaC::symbol> coordinates;
    std::vector<int> parallel_parent;
    std::vector<bool> angle;
};

/// coefficient · Π factors[k].first ^ factors[k].second, each factor sin or cos of
/// an atom.
struct ProductTerm {
    GiNaC::ex coefficient;
    std::vector<std::pair<GiNaC::ex, int>> factors;
};

/// The terms of one part of an expression (the coefficient of one monomial in q̇,
/// say) in product form, or nullopt where its Fourier form is kept, or must be
/// kept: a frequency that is not an integer combination of angle coordinates.
/// In a `spatial` mechanism (more than one group of parallel axes) products are
/// used unless every frequency is an angle a textbook writes as it is, one sum of
/// coordinates along a path of parallel axes (θ3, θ2 + θ3), and the Fourier form
/// has fewer terms; otherwise (planar chains: C12) only where they have fewer terms.
std::optional<std::vector<ProductTerm>> trig_products(const std::vector<TrigTerm>& terms, const AngleAtoms& atoms,
                                                     bool spatial);

}  // namespace eomgen
