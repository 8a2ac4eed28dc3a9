// Small oscillations about an equilibrium (ME G511 Lecture 24, the cart–spring–
// pendulum example; Goldstein, "Classical Mechanics", ch. 6).
//
// About a point q0 with q̇ = 0 and G(q0) = 0 the equations of motion
//   M(q) q̈ + H(q, q̇) + G(q) + D(q̇) = 0        (no applied torque)
// become, to first order in δq = q − q0 (H is quadratic in q̇, so it drops out),
//   M0 δq̈ + K δq = 0,   M0 = M(q0),   K = ∂G/∂q (q0)      (damping D is left out).
// Trying δq = v cos(ω t) gives the generalized eigenproblem (K − ω² M0) v = 0:
// the natural frequencies are the roots in λ = ω² of det(K − λ M0) = 0. A singular
// M0 (a massless coordinate, as the lecture's block) lowers the degree of that
// polynomial; each lost root is an infinite frequency (the coordinate follows the
// others instantly). ω² < 0 marks an unstable equilibrium.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

struct Linearization {
    /// The equilibrium: each coordinate's name and exact value (0 unless --at gave one).
    std::vector<std::pair<std::string, GiNaC::ex>> point;
    /// True: M0, K and the characteristic polynomial are exact and symbolic (small
    /// models). False (results kept as shared graphs): M0 and K are numbers at the
    /// parameters' defaults and only the numeric frequencies are given.
    bool exact = true;
    ExMatrix M0;  // M(q0)
    ExMatrix K;   // ∂G/∂q at q0
    /// det(K − λ M0) as a polynomial in λ = ω², expanded and normalised.
    GiNaC::ex characteristic;
    GiNaC::symbol lambda{"omega2"};
    /// The finite roots λ = ω², exact, when the polynomial has degree ≤ 2 (else empty).
    std::vector<GiNaC::ex> omega2;
    bool symbolic = false;  // whether `omega2` holds the exact roots
    /// ω² at the parameters' defaults, ascending; +infinity for an infinite frequency.
    std::vector<double> omega2_numeric;
    int infinite = 0;  // how many frequencies are infinite (singular M0)
};

/// `lin.characteristic` factored over the rationals where it factors (the elastic
/// pendulum's (m g r − m r² ω²)(k − m ω²)), for printing; as it is otherwise.
GiNaC::ex factored_characteristic(const Linearization& lin);

/// Parses "NAME=VALUE,NAME=VALUE" (values are expressions over the parameters,
/// e.g. theta1=-pi/2) into coordinate values; coordinates not named stay 0. Throws
/// ModelError (no file location) for an unknown name or a bad value.
std::vector<std::pair<std::string, GiNaC::ex>> parse_operating_point(const Model& model, const std::string& spec);

/// Linearizes `d` about `point` (one entry per coordinate, in coordinate order).
/// Throws ModelError when the point is not an equilibrium (G(q0) ≠ 0), naming the
/// coordinates whose generalized force does not vanish.
Linearization linearize(const Model& model, const Dynamics& d,
                        const std::vector<std::pair<std::string, GiNaC::ex>>& point);

/// Numeric generalized eigenvalues λ of K v = λ M0 v (symmetric K and M0, M0 ≥ 0
/// possibly singular), ascending, +infinity for each infinite one. Solved as
/// K⁻¹ M0 v = μ v, λ = 1/μ, when K is invertible, otherwise by QZ.
std::vector<double> generalized_frequencies_squared(const std::vector<std::vector<double>>& K,
                                                    const std::vector<std::vector<double>>& M0);

}  // namespace eomgen
