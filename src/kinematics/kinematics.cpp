#include "kinematics/kinematics.hpp"

#include "model/geometry.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// A frame orientation written as R = B · Rot(u, phi): the trailing rotation about a
// fixed local axis u is kept as an angle so that further rotations about u add to it.
struct Orientation {
    Mat3 B = mat3_identity();
    Vec3 u{0, 0, 1};
    ex phi = 0;

    Mat3 matrix() const { return phi.is_zero() ? B : mul(B, rot_axis(u, phi)); }
    void then(const Mat3& R) {
        if (is_identity(R)) return;
        B = mul(matrix(), R);
        phi = 0;
    }
    void rotate(const Vec3& axis, const ex& angle) {
        if (!phi.is_zero() && !equal(axis, u)) {
            B = matrix();
            phi = 0;
        }
        u = axis;
        phi = phi + angle;
    }
};

}  // namespace

Kinematics forward_kinematics(const Model& model) {
    const int n = model.dof();
    Kinematics k;
    std::vector<Orientation> orientation(model.links.size());
    k.links.resize(model.links.size());
    k.moves.assign(model.links.size(), std::vector<bool>(n, false));
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        Orientation o = link.parent >= 0 ? orientation[link.parent] : Orientation{};
        const Vec3 parent_p = link.parent >= 0 ? k.links[link.parent].p : Vec3{0, 0, 0};
        if (link.parent >= 0) k.moves[i] = k.moves[link.parent];
        // Joint frame: parent · pre.
        const Mat3 R_parent = o.matrix();
        const Vec3 p_joint = add(parent_p, mul(R_parent, link.pre.p));
        o.then(link.pre.R);
        const Mat3 R_joint = o.matrix();
        LinkKinematics& lk = k.links[i];
        lk.joint_axis = mul(R_joint, link.joint.axis);
        lk.joint_point = p_joint;
        Vec3 p_moved = p_joint;
        const int qi = model.drive(static_cast<int>(i)).index;
        if (link.joint.type == JointType::Revolute) {
            o.rotate(link.joint.axis, link.joint.position());
        } else if (link.joint.type == JointType::Prismatic) {
            p_moved = add(p_joint, scale(link.joint.position(), lk.joint_axis));
        }
        if (qi >= 0) k.moves[i][qi] = true;
        const Mat3 R_moved = o.matrix();
        lk.p = add(p_moved, mul(R_moved, link.post.p));
        o.then(link.post.R);
        orientation[i] = o;
        lk.R = o.matrix();
        lk.com = add(lk.p, mul(lk.R, link.com));
    }
    // Jacobians.
    for (size_t i = 0; i < model.links.size(); ++i) {
        LinkKinematics& lk = k.links[i];
        lk.Jv.assign(n, Vec3{0, 0, 0});
        lk.Jw.assign(n, Vec3{0, 0, 0});
        lk.Jw_body.assign(n, Vec3{0, 0, 0});
        const Mat3 Rt = transpose(lk.R);
        // Column j sums the joints q_j drives (its own; a coupled one's, times its multiplier).
        for (int a : model.moving_joints_to_base(static_cast<int>(i))) {
            const JointDrive d = model.drive(a);
            if (d.index < 0) continue;
            const LinkKinematics& jl = k.links[static_cast<size_t>(a)];
            const size_t j = static_cast<size_t>(d.index);
            if (model.links[static_cast<size_t>(a)].joint.type == JointType::Revolute) {
                lk.Jv[j] = add(lk.Jv[j], scale(d.scale, cross(jl.joint_axis, sub(lk.com, jl.joint_point))));
                lk.Jw[j] = add(lk.Jw[j], scale(d.scale, jl.joint_axis));
                lk.Jw_body[j] = add(lk.Jw_body[j], scale(d.scale, mul(Rt, jl.joint_axis)));
            } else {
                lk.Jv[j] = add(lk.Jv[j], scale(d.scale, jl.joint_axis));
            }
        }
    }
    return k;
}

}  // namespace eomgen
