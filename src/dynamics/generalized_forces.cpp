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
        const LinkKinematics& lk = kin.links[static_cast<size_t>(a.link)];
        for (int j = 0; j < n; ++j) {
            if (!kin.moves[static_cast<size_t>(a.link)][static_cast<size_t>(j)]) continue;
            const LinkKinematics& joint = kin.links[static_cast<size_t>(model.coordinate_links[j])];
            if (model.coordinate(j).type == JointType::Revolute) {
                // δp = z × (p − o) δq, δφ = z δq.
                const Vec3 v = cross(joint.joint_axis, sub(a.point, joint.joint_point));
                Q[j] += dot(a.force, v) + dot(a.torque, lk.Jw[j]);
            } else {
                Q[j] += dot(a.force, joint.joint_axis);
            }
        }
    }
    return Q;
}

}  // namespace eomgen
