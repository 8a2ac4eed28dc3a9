// The recursive Newton–Euler derivation (NPTEL Cobots, week 6 lecture 27;
// Luh, Walker & Paul 1980; Craig, "Introduction to Robotics", ch. 6), done
// symbolically and specialised to the model.
//
// Outward: ω, ω̇, the accelerations of the frames and the centres of mass;
// inward: the force f and moment n each parent exerts on its child; τ_i is the
// projection of n_i (revolute) or f_i (prismatic) on the joint axis. Every
// intermediate quantity that is not a number or a single symbol becomes a named
// temporary, and zeros and ones are eliminated as they arise, so the result is a
// straight-line program of near-minimal size: the source of the fastest inverse
// dynamics code.
#pragma once

#include "dynamics/equations.hpp"
#include "dynamics/lagrange.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

struct NewtonEulerOptions {
    /// Gravity, springs and damping in τ. Without them τ = M q̈ + H only.
    bool with_gravity = true;
    /// The model's external loads in τ (with_gravity only): τ = M q̈ + H + G + D − Q.
    bool with_loads = true;
    /// Parameters replaced by values before the derivation (baked constants):
    /// applied to every expression of the model (placements, axes, inertial
    /// parameters, springs, damping, gravity) before the recursion
    /// (model/bake.hpp: substitute_into_model), so numeric geometry folds into
    /// constants and its zeros prune the recursion.
    GiNaC::exmap substitutions;
    /// The program's temporaries are prefix0, prefix1, ... (pick one that no model
    /// symbol starts with, e.g. with model/cpp_names.hpp's temporary_prefix).
    std::string prefix = "t";
};

/// τ(q, q̇, q̈) as a straight-line program: outputs are τ_0..τ_{n-1}; the
/// program's temporaries are the recursion's intermediates, in link-frame
/// coordinates (Craig §6.5): each distinct definition once, sin/cos of each
/// coordinate once, no temporary for numbers, symbols or negated symbols, no
/// multiplication by 0 or ±1, and only the temporaries τ needs.
/// With with_gravity, τ_i also holds the spring force k_i (q_i − rest_i) and the
/// damping b_i q̇_i, i.e. τ = M q̈ + H + G + D as in Dynamics; without it,
/// τ = M q̈ + H.
Program newton_euler_tau_program(const Model& model, const NewtonEulerOptions& options = {});

/// The full result through Newton–Euler, the recursion run with plain (shared,
/// unexpanded) expressions instead of temporaries:
///   τ = RNE(q, q̇, q̈) with gravity, springs and damping,
///   G = RNE(q, 0, 0) gravity and springs,  H = RNE(q, q̇, 0) without gravity,
///   M e_j = RNE(q, 0, e_j) without gravity,  D = b q̇,
///   C from the Christoffel symbols of M,  T = ½ q̇ᵀ M q̇,  V = −Σ m_i g·c_i + springs.
/// Small models (small_enough_to_simplify, DeriveOptions::simplify) are brought to
/// trig_canonical form, like derive_lagrange. `reactions` holds, per link in model
/// order, the force and the moment the parent exerts on the link at the full state
/// (q, q̇, q̈, with gravity), base-frame components, the moment taken about the
/// link frame's origin.
Dynamics derive_newton_euler(const Model& model, const DeriveOptions& options = {});

}  // namespace eomgen
