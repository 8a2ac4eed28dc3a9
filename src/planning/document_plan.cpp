#include "planning/document_plan.hpp"

#include "dynamics/lagrange.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

bool latex_shows_steps(const Model& model, const Dynamics& d) {
    return d.simplified && model.dof() <= kMaxStepsDof && static_cast<int>(d.steps.size()) == model.dof();
}

namespace {

Vec3 canonical(const Vec3& v) { return {trig_canonical(v[0]), trig_canonical(v[1]), trig_canonical(v[2])}; }

std::vector<LinkMotion> link_motion(const Model& m) {
    const Kinematics kin = forward_kinematics(m);
    const auto qd = m.qd();
    std::vector<LinkMotion> motion;
    for (const LinkKinematics& lk : kin.links) {
        Vec3 omega{0, 0, 0}, v{0, 0, 0};
        for (int j = 0; j < m.dof(); ++j) {
            omega = add(omega, scale(qd[j], lk.Jw[j]));
            v = add(v, scale(qd[j], lk.Jv[j]));
        }
        Vec3 omega_dot, a;
        for (int c = 0; c < 3; ++c) {
            omega_dot[c] = time_derivative(m, omega[c]);
            a[c] = time_derivative(m, v[c]);
        }
        motion.push_back({canonical(omega), canonical(omega_dot), canonical(a)});
    }
    return motion;
}

}  // namespace

DocumentPlan plan_document(const Model& model, const Dynamics& d) {
    DocumentPlan plan;
    if (d.method == Method::NewtonEuler) {
        if (d.simplified && model.dof() <= kMaxStepsDof && d.reactions.size() == model.links.size())
            plan.motion = link_motion(model);
    } else if (latex_shows_steps(model, d)) {
        plan.energies = link_energies(model);
    }
    if (!model.loads.empty()) {
        plan.loads = applied_loads(model, forward_kinematics(model));
        if (d.simplified)
            for (auto& l : plan.loads) {
                l.force = canonical(l.force);
                l.point = canonical(l.point);
                l.torque = canonical(l.torque);
            }
    }
    return plan;
}

}  // namespace eomgen
