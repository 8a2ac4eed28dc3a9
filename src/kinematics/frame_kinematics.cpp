#include "kinematics/frame_kinematics.hpp"

#include "model/geometry.hpp"

namespace eomgen {

namespace {

// ω, and the acceleration terms at q̈ = 0 (α and the origin's a), of a frame.
struct Motion {
    Vec3 w{0, 0, 0}, alpha{0, 0, 0}, a{0, 0, 0};
};

// A point at offset d from the origin of a frame moving with `m`, rigidly attached:
// a = a_0 + α × d + ω × (ω × d).
Vec3 rigid_acceleration(const Motion& m, const Vec3& d) {
    return add(m.a, add(cross(m.alpha, d), cross(m.w, cross(m.w, d))));
}

}  // namespace

std::vector<FrameKinematics> frame_kinematics(const Model& model, const Kinematics& k) {
    const int n = model.dof();
    std::vector<Motion> motion(model.links.size());
    std::vector<FrameKinematics> frames;
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        const LinkKinematics& lk = k.links[i];
        const Motion parent = link.parent >= 0 ? motion[link.parent] : Motion{};
        const Vec3 parent_p = link.parent >= 0 ? k.links[link.parent].p : Vec3{0, 0, 0};
        Motion& m = motion[i];
        const GiNaC::ex qd = link.joint.type == JointType::Fixed ? GiNaC::ex(0) : link.joint.velocity();
        const Vec3 z_qd = scale(qd, lk.joint_axis);
        if (link.joint.type == JointType::Revolute) {
            // The joint point o is fixed to the parent; the origin turns about o with ω.
            const Vec3 to_joint = sub(lk.joint_point, parent_p), from_joint = sub(lk.p, lk.joint_point);
            m.w = add(parent.w, z_qd);
            m.alpha = add(parent.alpha, cross(parent.w, z_qd));
            Motion at_joint = parent;
            at_joint.a = rigid_acceleration(parent, to_joint);
            at_joint.w = m.w;
            at_joint.alpha = m.alpha;
            m.a = rigid_acceleration(at_joint, from_joint);
        } else {
            // Fixed or prismatic: the orientation moves with the parent; a slide along
            // z adds the Coriolis term 2 ω × z q̇.
            const Vec3 d = sub(lk.p, parent_p);
            m.w = parent.w;
            m.alpha = parent.alpha;
            m.a = add(rigid_acceleration(parent, d), scale(2, cross(parent.w, z_qd)));
        }
        FrameKinematics f;
        f.name = link.name;
        f.link = static_cast<int>(i);
        f.R = lk.R;
        f.p = lk.p;
        f.Jdot_qd_linear = m.a;
        f.Jdot_qd_angular = m.alpha;
        frames.push_back(std::move(f));
    }
    for (const Frame& extra : model.frames) {
        const FrameKinematics& on = frames[extra.parent];
        FrameKinematics f;
        f.name = extra.name;
        f.link = extra.parent;
        f.R = mul(on.R, extra.origin.R);
        const Vec3 d = mul(on.R, extra.origin.p);
        f.p = add(on.p, d);
        f.Jdot_qd_linear = rigid_acceleration(motion[extra.parent], d);
        f.Jdot_qd_angular = on.Jdot_qd_angular;
        frames.push_back(std::move(f));
    }
    for (FrameKinematics& f : frames) {
        f.Jv.assign(n, Vec3{0, 0, 0});
        f.Jw.assign(n, Vec3{0, 0, 0});
        for (int a : model.moving_joints_to_base(f.link)) {
            const JointDrive d = model.drive(a);
            if (d.index < 0) continue;
            const LinkKinematics& jl = k.links[static_cast<size_t>(a)];
            const size_t j = static_cast<size_t>(d.index);
            if (model.links[static_cast<size_t>(a)].joint.type == JointType::Revolute) {
                f.Jv[j] = add(f.Jv[j], scale(d.scale, cross(jl.joint_axis, sub(f.p, jl.joint_point))));
                f.Jw[j] = add(f.Jw[j], scale(d.scale, jl.joint_axis));
            } else {
                f.Jv[j] = add(f.Jv[j], scale(d.scale, jl.joint_axis));
            }
        }
    }
    return frames;
}

}  // namespace eomgen
