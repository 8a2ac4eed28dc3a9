// The generalized forces of the model's external loads (`loads:`): by virtual
// work, δW = Σ_loads F · δp + N · δφ = Σ_j Q_j δq_j, so
//   Q_j = Σ_loads F · ∂p/∂q_j + N · J_ω,j,
// with p the point the force acts at and J_ω,j the column of the link's angular
// Jacobian (base axes). The equations of motion become
//   τ = M q̈ + H + G + D − Q.
#pragma once

#include <vector>

#include "dynamics/equations.hpp"
#include "kinematics/kinematics.hpp"

namespace eomgen {

/// A load as it acts, in base axes: the force, the point it acts at and the torque.
struct AppliedLoad {
    int link = -1;
    Vec3 force, point, torque;
};

/// The model's loads in base axes at the configuration `kin` describes.
std::vector<AppliedLoad> applied_loads(const Model& model, const Kinematics& kin);

/// Q (one entry per coordinate; zeros without loads).
ExVector generalized_forces(const Model& model, const Kinematics& kin);

}  // namespace eomgen
