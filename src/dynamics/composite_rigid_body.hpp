// The mass matrix by the composite-rigid-body algorithm (Walker & Orin 1982,
// method 3; R. Featherstone, "Rigid Body Dynamics Algorithms", §6.2), done
// symbolically and specialised to the model, like the Newton–Euler program.
//
// Backward over the links, each link's composite body (itself and everything it
// carries) is kept as mass m, first moment h = m c and inertia I about the frame
// origin, expressed in the link's own frame, and moved to the parent frame one
// elementary step at a time (post, joint, pre), so that constant placements with
// zeros and ones cost little and the joint rotation is a plane rotation. For each
// joint k the spatial force f = I_k^c S_k of a unit acceleration of joint k is
// carried towards the base; M_lk = S_lᵀ f at every ancestor joint l. Every
// intermediate becomes a named temporary (ProgramBuilder), so the result is a
// straight-line program that is far smaller than the closed-form M of the
// Lagrange derivation for 6-dof arms.
#pragma once

#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// The lower triangle of M(q) row by row (M00, M10, M11, M20, ...) as a program
/// over the coordinates and the model's remaining parameters.
Program composite_rigid_body_mass_matrix(const Model& model);

}  // namespace eomgen
