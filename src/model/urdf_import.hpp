// Reading a URDF robot description (through urdfdom) into a Model (docs/model-file.md,
// "URDF files").
//
// The mapping, link by link (URDF frames are placed like a YAML link's `origin`):
//   joint <origin xyz rpy>      -> pre (R(rpy) = Rz(yaw) Ry(pitch) Rx(roll)), post = I
//   joint <axis>                -> axis, normalised
//   revolute, continuous        -> revolute (limits are ignored)
//   prismatic, fixed            -> prismatic, fixed
//   <mimic joint multiplier offset> -> a coupled joint (model/joint_coupling.hpp); on a
//                                  fixed joint it is ignored with a warning
//   floating, planar            -> rejected (ModelError naming the joint, at its line)
//   link <inertial>             -> mass; com = inertial origin xyz; the inertia tensor,
//                                  given in the inertial frame, turned into link-frame
//                                  axes: I_link = R I_inertial Rᵀ, R = R(inertial rpy)
// Numbers stay exact where the file's decimals are: each double urdfdom read is
// written back in its shortest round-trip decimal form ("0.34") and read as the
// rational 17/50 (model/expression.hpp); a rotation whose entries are all 0, ±1/2,
// ±√2/2, ±√3/2 or ±1 (rpy in multiples of π/4 and π/6) is exact, any other is
// kept in floating point. Masses and inertias stay numbers (no parameters); gravity
// is [0, 0, -g] with the parameter g = 9.81.
// Names become identifiers (characters outside [A-Za-z0-9_] -> '_'): URDF link names
// name the model's links, URDF joint names its coordinates. The URDF's root link is
// the fixed base (its own inertia does not matter); the links follow depth first,
// children in the order their joints appear in the file.
#pragma once

#include <string>

#include "model/model.hpp"

namespace eomgen {

struct UrdfOptions {
    /// The link taken as the fixed base; "" = the URDF's root link. Links outside
    /// its subtree are dropped.
    std::string root;
    /// When given, only the chain from `root` down to this link is kept (links off
    /// the path dropped); it must lie below `root`.
    std::string tip;
};

/// Reads and validates a URDF file. Throws ModelError (FILE:LINE:COL where the
/// element is found in the text, line 0 when it cannot be). With
/// `model.allow_inconsistent_inertia`, an inconsistent inertia tensor is a warning
/// (Model::warnings, at its link) instead.
Model load_urdf(const std::string& path, const UrdfOptions& options = {}, const ModelOptions& model = {});
/// The same from text; `filename` names the source in messages and Model::source.
Model parse_urdf(const std::string& text, const std::string& filename, const UrdfOptions& options = {},
                 const ModelOptions& model = {});

}  // namespace eomgen
