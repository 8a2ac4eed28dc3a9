// Coupled joints (a URDF `<mimic>`, the model file's `mimic: {joint, multiplier,
// offset}`): q_follower = multiplier · q_leader + offset, as a gripper's second
// finger follows the first.
//
// A follower has no coordinate of its own. Its displacement is multiplier · q_leader
// with the constant offset folded into its placement (pre' = pre · Joint(offset)), so
// the kinematics, the energies and the recursions see the mechanism in its
// independent coordinates and every equation is the reduced one: with S = ∂q_all/∂q,
// M_r = Sᵀ M S, H_r = Sᵀ H, G_r = Sᵀ G, and the follower's joint torque reaches its
// leader as multiplier · τ (Model::drive).
#pragma once

#include "model/model.hpp"

namespace eomgen {

/// Resolves every joint's `mimic`: finds the leading coordinate by name (the model's
/// or the file's; through a follower of a follower, composing their multipliers and
/// offsets), folds the offset into the link's placement, writes the follower's
/// symbols in the loads in the leader's, and rebuilds the coordinates. Throws
/// ModelError at the mimic for a leader that is no moving joint of the model, a
/// cycle, a multiplier that is zero or not a number, or a spring, damping, rotor or
/// friction on the follower (they belong on the leader).
void resolve_couplings(Model& model);

}  // namespace eomgen
