// The kinematics of every named frame of a model, symbolically, in the base frame:
// the links' frames in file order (fixed links included), then the model's extra
// `frames:`. Per frame: its pose, the Jacobian of its origin's velocity and of its
// angular velocity, and J̇ q̇ (the frame's acceleration at q̈ = 0), from an outward
// velocity and acceleration recursion over the links.
#pragma once

#include <string>
#include <vector>

#include "kinematics/kinematics.hpp"
#include "model/model.hpp"

namespace eomgen {

struct FrameKinematics {
    std::string name;
    int link = -1;  // the link the frame is fixed to (its own, for a link frame)
    Mat3 R;         // base <- frame
    Vec3 p;
    /// One column per coordinate: the linear velocity of the origin (Jv) and the
    /// angular velocity (Jw), base axes; zero where the coordinate does not move it.
    std::vector<Vec3> Jv, Jw;
    /// J̇ q̇: the origin's acceleration and the angular acceleration at q̈ = 0.
    Vec3 Jdot_qd_linear, Jdot_qd_angular;
};

/// The frames of `model` in order (n_links link frames, then Model::frames); `k` is
/// forward_kinematics(model).
std::vector<FrameKinematics> frame_kinematics(const Model& model, const Kinematics& k);

}  // namespace eomgen
