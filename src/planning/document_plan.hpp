// The derivation document's plan: the per-link quantities the LaTeX document shows
// as the steps of the derivation, derived here so that the document's emitter
// only prints. A Lagrange derivation shows each link's energies (link_energy.hpp);
// a Newton–Euler derivation shows each link's angular velocity and acceleration and
// the acceleration of its centre of mass, then the parent's reaction force and
// moment (Dynamics::reactions). Steps are shown for small models in closed form
// only (at most kMaxStepsDof coordinates); otherwise the document gives the results.
#pragma once

#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/link_energy.hpp"
#include "model/model.hpp"

namespace eomgen {

/// The largest number of coordinates for which the document shows the steps.
constexpr int kMaxStepsDof = 3;

/// One link's motion in the Newton–Euler steps: base-frame components, each in
/// trig-canonical form.
struct LinkMotion {
    Vec3 omega;         // angular velocity ω_i
    Vec3 omega_dot;     // angular acceleration ω̇_i
    Vec3 acceleration;  // acceleration of the centre of mass v̇_ci
};

struct DocumentPlan {
    /// Lagrange steps: one entry per link, model order; empty when not shown.
    std::vector<LinkEnergy> energies;
    /// Newton–Euler steps: one entry per link, model order; empty when not shown.
    std::vector<LinkMotion> motion;
    /// The model's loads in base axes (trig-canonical when d is simplified), for the
    /// virtual-work step; empty without loads.
    std::vector<AppliedLoad> loads;
    bool shows_lagrange_steps() const { return !energies.empty(); }
    bool shows_newton_euler_steps() const { return !motion.empty(); }
};

/// True when the Lagrange steps of `d` are shown: a closed-form derivation of at
/// most kMaxStepsDof coordinates with its literal steps kept.
bool latex_shows_steps(const Model& model, const Dynamics& d);

/// What the document of `d` (derived from `model`) shows beyond the results.
DocumentPlan plan_document(const Model& model, const Dynamics& d);

}  // namespace eomgen
