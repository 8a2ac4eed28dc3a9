#include "dynamics/generalized_forces.hpp"

#include "model/geometry.hpp"

namespace eomgen {

std::vector<AppliedLoad> applied_loads(const Model& model, const Kinematics& kin) {
    std::vector<AppliedLoad> out;
    for (const Load& load : model.loads) {
        const LinkKinematics& lk = kin.links[static_cast<size_t>(load.link)];
        AppliedLoad a;
        a.link = load.link;
        a.force = load.link_axes ? mul(lk.R, load.force) : load.force;
        a.torque = load.link_axes ? mul(lk.R, load.torque) : load.torque;
        a.point = add(lk.p, mul(lk.R, load.point));
        out.push_back(a);
    }
    return out;
}

ExVector generalized_forces(const Model& model, const Kinematics& kin) {
    const int n = model.dof();
    ExVector Q(n, 0);
    for (const AppliedLoad& a : applied_loads(model, kin)) {
        // Every joint above the link, on the coordinate that drives it (times a coupled
        // joint's multiplier).
        for (int at : model.moving_joints_to_base(a.link)) {
            const JointDrive d = model.drive(at);
            if (d.index < 0) continue;
            const LinkKinematics& joint = kin.links[static_cast<size_t>(at)];
            if (model.links[static_cast<size_t>(at)].joint.type == JointType::Revolute) {
                // δp = z × (p − o) δq, δφ = z δq.
                const Vec3 v = cross(joint.joint_axis, sub(a.point, joint.joint_point));
                Q[d.index] += d.scale * (dot(a.force, v) + dot(a.torque, joint.joint_axis));
            } else {
                Q[d.index] += d.scale * dot(a.force, joint.joint_axis);
            }
        }
    }
    return Q;
}

}  // namespace eomgen
