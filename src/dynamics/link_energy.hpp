// Per-link energies for the step-by-step derivation (ME G511 Lecture 24: the
// kinetic energy of a rigid link is T_i = ½ m_i v_ci² + ½ ω_iᵀ I_i ω_i, its
// potential energy V_i = −m_i g·p_ci, plus ½ k (q − rest)² for a spring at its joint).
// The velocity is the time derivative of the centre-of-mass position (chain rule,
// time_derivative) and ω comes from Rᵀ Ṙ, so ΣT_i is an independent route to the
// Lagrangian's T; the sums equal Dynamics::T and Dynamics::V.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

struct LinkEnergy {
    std::string link;       // the link's name
    bool has_mass = false;  // m ≠ 0
    bool has_inertia = false;
    Vec3 com;               // centre of mass, base frame, canonical form
    Vec3 velocity;          // d/dt com
    GiNaC::ex v2;           // velocity · velocity
    Vec3 omega;             // angular velocity, link-frame axes
    GiNaC::ex T, V;         // kinetic and potential energy of the link
};

/// One entry per link, in model order; every expression in trig-canonical form.
std::vector<LinkEnergy> link_energies(const Model& model);

}  // namespace eomgen
