// Symbolic forward kinematics: every link frame, centre of mass, joint axis and
// the link Jacobians, in the base frame.
//
// Rotations about parallel consecutive joint axes are merged before they are
// written out, so a planar chain gives cos(theta1 + theta2) (the lecture's C12)
// rather than its expansion, and expressions stay small without any trigonometric
// simplification afterwards.
#pragma once

#include <vector>

#include "model/model.hpp"

namespace eomgen {

struct LinkKinematics {
    Mat3 R;           // orientation of the link frame (base frame axes)
    Vec3 p;           // origin of the link frame
    Vec3 com;         // centre of mass
    Vec3 joint_axis;  // unit joint axis z_i (base frame)
    Vec3 joint_point; // a point o_i on the joint axis (base frame)
    /// Jacobians of the centre of mass: v_c = Σ_j Jv[j] q̇_j and, in link-frame axes,
    /// ω = Σ_j Jw_body[j] q̇_j; one column per coordinate (zero if j does not move the link).
    std::vector<Vec3> Jv;
    std::vector<Vec3> Jw_body;
    std::vector<Vec3> Jw;  // the same angular Jacobian in base-frame axes
};

struct Kinematics {
    std::vector<LinkKinematics> links;  // in model link order
    /// ancestor[i][j]: coordinate j moves link i.
    std::vector<std::vector<bool>> moves;
};

Kinematics forward_kinematics(const Model& model);

}  // namespace eomgen
