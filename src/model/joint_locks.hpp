// Reduced models: joints made fixed at a value (--lock JOINT[=VALUE], --lock-subtree
// LINK), as Pinocchio's buildReducedModel does, so that a user can drop a gripper, an
// arm or a mimic finger from a published description without editing it.
//
// A locked joint's motion at its value is folded into its placement: the link frame
// stays X_parent · pre · Joint(value) · post, with pre' = pre · Joint(value) and the
// joint fixed; its spring, damping, rotor and friction go with it (a fixed joint does
// no work), and it leaves the coordinates. Its coordinate's symbols in the model's
// loads become the value (velocity and acceleration 0).
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

/// Applies `options.locks` and `options.locked_subtrees` to `model` (joints and links
/// named as the model or the URDF names them). Throws ModelError (at the model file)
/// for a name that names no moving joint or no link, or a value that is not a number.
void lock_joints(Model& model, const ModelOptions& options);

/// A joint's motion at `value` as a constant transform (Joint(value) of model.hpp):
/// exact where the rotation's entries are numbers (0, pi/2, ...), in floating point
/// otherwise.
Transform joint_motion(const Joint& j, const GiNaC::ex& value);

/// The joint a --lock names: "JOINT" of "JOINT=VALUE" (the URDF importer asks, to
/// accept a mimic joint that will be locked).
std::string locked_joint_name(const std::string& lock);

}  // namespace eomgen
