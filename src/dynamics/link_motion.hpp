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
#include "kinematics/joint_frames.hpp"
#include "model/geometry.hpp"
#include "model/model.hpp"
#include "simplification/program_builder.hpp"

namespace eomgen {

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
