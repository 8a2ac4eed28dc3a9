// Every named frame's pose and Jacobian (frame_kinematics.hpp's quantities) as
// straight-line programs built by an outward recursion over the links, base axes,
// each intermediate a temporary (simplification/program_builder.hpp):
//   R_J = R_p · pre.R,  o_i = p_p + R_p · pre.p          (joint frame, joint point)
//   z_i = R_J · axis,   R_M = R_J · Joint(q)             (axis; moved joint frame)
//   p_i = o_i + R_M · post.p (+ q z_i, prismatic),  R_i = R_M · post.R
// and per frame f, walking from its link towards the base, the vector d = p_f − o_i
// to each joint point it passes (one sum per nonzero offset), for the Jacobian
// column z_i × d (revolute) or z_i (prismatic). Frames that share an origin share
// every d, and links share their parents' rotations and positions, so the programs
// of all frames together are much smaller than the frames' closed forms one by one.
#pragma once

#include <string>

#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// Raw programs (not yet prepared for code), outputs as KinematicsPlan::all_poses
/// (per frame R by rows, then p) and KinematicsPlan::all_jacobians (per frame, column
/// by column: v, then ω); temporaries named prefix0, prefix1, ...
struct FrameRecursionPrograms {
    Program poses, jacobians;
};
FrameRecursionPrograms frame_recursion_programs(const Model& model, const std::string& prefix);

}  // namespace eomgen
