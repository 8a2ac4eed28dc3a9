// The Lagrange–Euler derivation (ME G511 Lecture 24; Spong, Hutchinson &
// Vidyasagar, "Robot Modeling and Control", ch. 7).
//
// L = T − V with T = ½ q̇ᵀ M(q) q̇ and M assembled from the link Jacobians,
//   M = Σ_i m_i Jv_iᵀ Jv_i + Jω_iᵀ I_i Jω_i          (I_i about the centre, link axes),
// so that ∂L/∂q̇ = M q̇, d/dt(M q̇) = M q̈ + Ṁ q̇ and ∂T/∂q_i = ½ q̇ᵀ (∂M/∂q_i) q̇:
//   τ = M q̈ + C q̇ + G + D,  C_ij = Σ_k Γ_ijk q̇_k,
//   Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i)   (Christoffel symbols),
//   G = ∂V/∂q,  D = b q̇.
// Shared subexpressions stay shared (nothing is expanded) unless the model is small
// enough to be shown in the lecture's compact form; then the literal steps
// ∂L/∂q̇_i, d/dt ∂L/∂q̇_i (chain rule over q and q̇), ∂L/∂q_i are also formed from
// T = Σ ½ m v·v + ½ ωᵀ I ω, and checked against the structured result.
#pragma once

#include <functional>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

enum class SimplifyMode { Auto, Always, Never };

struct DeriveOptions {
    SimplifyMode simplify = SimplifyMode::Auto;
};

/// Whether Auto simplifies this model: up to 4 coordinates, or a planar chain
/// (all joint axes parallel) of up to 7.
bool small_enough_to_simplify(const Model& model);

/// The form of the results, for both derivations: `derive(simplify, budget)` in the
/// closed form when asked to (Always, no budget), or for a model small enough when
/// its canonical forms stay within the budget of 400 terms (Auto; on
/// TrigFormTooLarge it derives again); otherwise shared.
Dynamics derive_in_form(const Model& model, SimplifyMode mode, const std::function<Dynamics(bool, size_t)>& derive);

Dynamics derive_lagrange(const Model& model, const DeriveOptions& options = {});

/// Total time derivative by the chain rule: Σ_j ∂e/∂q_j q̇_j + ∂e/∂q̇_j q̈_j.
GiNaC::ex time_derivative(const Model& model, const GiNaC::ex& e);

}  // namespace eomgen
