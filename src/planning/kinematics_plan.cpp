#include "planning/kinematics_plan.hpp"

#include "kinematics/frame_kinematics.hpp"
#include "kinematics/frame_recursion.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/program_transforms.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

void append(std::vector<ex>& out, const Vec3& v) { out.insert(out.end(), v.begin(), v.end()); }

const char* const kClosedForms = "common subexpressions of the frames' closed forms";
const char* const kRecursion = "outward recursion over the links";

// The program of `a` and `b` (formulation, program) with fewer operations, `a` on ties.
AllFrames cheaper(const std::pair<std::string, Program>& a, const std::pair<std::string, Program>& b) {
    const OperationCount ca = count_operations(a.second), cb = count_operations(b.second);
    const bool first = total_operations(ca) <= total_operations(cb);
    const auto& chosen = first ? a : b;
    const auto& other = first ? b : a;
    return {chosen.second, chosen.first, other.first, first ? cb : ca};
}

}  // namespace

KinematicsPlan plan_kinematics(const Model& model, const std::string& prefix, const std::set<std::string>& taken) {
    const int n = model.dof();
    const Kinematics k = forward_kinematics(model);
    const std::vector<FrameKinematics> frames = frame_kinematics(model, k);
    auto program = [&](const std::vector<ex>& outputs) {
        return prepare_for_code(eliminate_common_subexpressions(outputs, "_k"), prefix, taken);
    };
    KinematicsPlan plan;
    plan.n_links = static_cast<int>(model.links.size());
    std::vector<ex> all_poses, all_jacobians;
    for (const FrameKinematics& f : frames) {
        std::vector<ex> pose, jacobian, jdot;
        for (const auto& row : f.R) pose.insert(pose.end(), row.begin(), row.end());
        append(pose, f.p);
        for (int j = 0; j < n; ++j) {
            append(jacobian, f.Jv[j]);
            append(jacobian, f.Jw[j]);
        }
        append(jdot, f.Jdot_qd_linear);
        append(jdot, f.Jdot_qd_angular);
        plan.frames.push_back({f.name, program(pose), program(jacobian), program(jdot)});
        all_poses.insert(all_poses.end(), pose.begin(), pose.end());
        all_jacobians.insert(all_jacobians.end(), jacobian.begin(), jacobian.end());
    }
    // Every frame at once: one program, so that the frames share their sines, cosines
    // and subexpressions (a frame's pose and Jacobian build on its parent's).
    const FrameRecursionPrograms recursion = frame_recursion_programs(model, "_kr");
    plan.all_poses = cheaper({kClosedForms, program(all_poses)},
                             {kRecursion, prepare_for_code(recursion.poses, prefix, taken)});
    plan.all_jacobians = cheaper({kClosedForms, program(all_jacobians)},
                                 {kRecursion, prepare_for_code(recursion.jacobians, prefix, taken)});
    // Centre of mass: Σ m_i c_i / Σ m_i.
    ex mass = 0;
    Vec3 moment{0, 0, 0};
    for (size_t i = 0; i < model.links.size(); ++i) {
        mass += model.links[i].mass;
        moment = add(moment, scale(model.links[i].mass, k.links[i].com));
    }
    if (!mass.is_zero()) plan.center_of_mass = program({moment[0] / mass, moment[1] / mass, moment[2] / mass});
    // Σ_k J_kᵀ f_k over the link frames.
    std::vector<ex> forces(n, ex(0));
    for (int l = 0; l < plan.n_links; ++l) {
        Vec3 force, moment_about_origin;
        for (int r = 0; r < 3; ++r) {
            plan.wrench_inputs.emplace_back("f_ext_" + std::to_string(r) + "_" + std::to_string(l));
            force[r] = plan.wrench_inputs.back();
        }
        for (int r = 0; r < 3; ++r) {
            plan.wrench_inputs.emplace_back("f_ext_" + std::to_string(r + 3) + "_" + std::to_string(l));
            moment_about_origin[r] = plan.wrench_inputs.back();
        }
        const FrameKinematics& f = frames[l];
        for (int j = 0; j < n; ++j) forces[j] += dot(f.Jv[j], force) + dot(f.Jw[j], moment_about_origin);
    }
    plan.wrench_forces = program(forces);
    return plan;
}

OperationCount operations_of(const std::vector<FramePrograms>& frames, Program FramePrograms::*which) {
    OperationCount c;
    for (const FramePrograms& f : frames) c += count_operations(f.*which);
    return c;
}

}  // namespace eomgen
