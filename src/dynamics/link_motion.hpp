// The outward pass of the symbolic Newton–Euler recursion: per link, in its own
// frame, the angular velocity ω, the angular acceleration ω̇ and the acceleration
// of the link frame's origin (gravity carried as the base acceleration −g), with
// the constant offsets between each link and its parent (newton_euler.cpp's
// header comment gives the equations). Shared by the Newton–Euler derivation
// (dynamics/newton_euler.cpp, which adds the inward pass) and the inertial-parameter
// regressor (dynamics/regressor.cpp, which uses the same motion linearly).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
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

/// U = [ω̇×] + [ω×]², so that ω̇ × v + ω × (ω × v) = U v; also the products ω_a ω_b.
struct Spin {
    Mat3 U = mat3_zero();
    Mat3 P = mat3_zero();  // P[a][b] = ω_a ω_b

    Spin() = default;
    Spin(const Vec3& w, const Vec3& wd, const Keep& keep);
    /// From given products P (ω_a ω_b, or in the adaptive regressor the symmetric
    /// bilinear ½(ω_a ω_r,b + ω_r,a ω_b) in their place: [ω×]² = P − tr(P) E is linear in P).
    Spin(const Mat3& products, const Vec3& wd);
    Vec3 times(const Vec3& v, const Keep& keep) const;
};

/// The state the recursion is run at: q̇ and q̈ may be the symbols, zeros or a unit
/// vector (Walker & Orin's method for the mass matrix columns).
struct RecursionState {
    ExVector qd, qdd;
    bool gravity = true;
    bool springs = true;
    bool damping = true;
    bool loads = true;  // the model's external loads (`loads:`)
};

/// The outward pass's result, per link in model order, link-frame components.
struct OutwardMotion {
    std::vector<JointFrames> frames;
    std::vector<Vec3> w, wd, a;  // ω, ω̇, the acceleration of the link frame's origin (with −g)
    std::vector<Spin> spin;
};

/// Runs the outward pass; `per_link(i, motion)` is called at the end of link i's
/// step (its ω, ω̇, a and spin set), so that a caller's per-link quantities are
/// defined in the link's section of the program.
OutwardMotion outward_pass(const Model& model, const RecursionState& st, const Keep& keep,
                        const std::function<void(size_t, const OutwardMotion&)>& per_link);

}  // namespace eomgen
