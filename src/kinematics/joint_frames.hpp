// The pieces the symbolic recursions over the links share (the frames' poses and
// Jacobians, kinematics/frame_recursion.cpp; the Newton–Euler passes and the
// regressors, dynamics/link_motion.hpp): how an intermediate is kept, and the
// constant offsets and rotation factors between a link and its parent.
#pragma once

#include <string>

#include "model/geometry.hpp"
#include "model/model.hpp"
#include "simplification/program_builder.hpp"

namespace eomgen {

/// How the recursion keeps an intermediate: as a temporary of a program being
/// built, or (without a builder) as the plain expression, shared in a DAG.
/// Before a definition is recorded it is expanded where that is cheaper (products
/// of numeric constants cancel, a − a vanishes), and −(a·b) is recorded as a·b and
/// used negated, so that sign-flipped copies share one temporary.
class Keep {
public:
    explicit Keep(ProgramBuilder* builder) : builder_(builder) {}
    GiNaC::ex operator()(const GiNaC::ex& e) const;
    Vec3 operator()(const Vec3& v) const { return {(*this)(v[0]), (*this)(v[1]), (*this)(v[2])}; }
    Mat3 operator()(const Mat3& m) const { return {(*this)(m[0]), (*this)(m[1]), (*this)(m[2])}; }

    /// For the reader of the generated code (ProgramBuilder::set_section, name).
    void section(const std::string& s) const {
        if (builder_) builder_->set_section(s);
    }
    /// The components of a kept vector: NAME_x, NAME_y, NAME_z.
    void name(const Vec3& v, const std::string& name) const;

private:
    ProgramBuilder* builder_;
};

/// The constant offsets and the rotation factors between a link and its parent.
struct JointFrames {
    Mat3 pre_R, post_R, joint_R;  // joint_R = Joint(q), its sine and cosine kept once
    Mat3 pre_Rt, post_Rt, joint_Rt;
    Vec3 z, r, s;  // axis (link frame), M -> o_i (link frame), parent origin -> joint point (parent frame)
    Vec3 slide;    // prismatic: q · axis in the joint frame; else 0

    JointFrames(const Link& link, const Keep& keep);
    /// ⁱR_p v and ᵖR_i v, one factor at a time.
    Vec3 to_child(const Vec3& v, const Keep& keep) const;
    Vec3 to_parent(const Vec3& v, const Keep& keep) const;
    /// The moved joint point M relative to the parent's origin, parent frame.
    Vec3 arm(const Keep& keep) const;
};

}  // namespace eomgen
