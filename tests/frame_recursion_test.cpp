// The outward recursion of src/kinematics/frame_recursion.hpp: every frame's pose
// and Jacobian from its two programs equal KDL's (ChainFkSolverPos_recursive and
// ChainJntToJacSolver; trees by TreeJntToJacSolver) on the shipped models, on
// seeded random chains and trees (prismatic and fixed joints, non-unit and oblique
// axes, dh/mdh placements) and on CAD-precision chains, whether or not the plan
// chooses the recursion for them; and the kinematics plan of the KUKA iiwa 7
// computes each sine and cosine once for all its frames.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/frame_recursion.hpp"
#include "model/model_loader.hpp"
#include "planning/kinematics_plan.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/program_transforms.hpp"
#include "support/compare.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/random_chain.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

void check_against_kdl(const Model& model, unsigned seed) {
    SCOPED_TRACE(model.name);
    const int n = model.dof();
    const test::NumericModel nm(model);
    const test::KdlOracle kdl(nm);
    const FrameRecursionPrograms programs = frame_recursion_programs(model, "_t");
    const size_t frames = model.links.size() + model.frames.size();
    ASSERT_EQ(programs.poses.outputs.size(), 12 * frames);
    ASSERT_EQ(programs.jacobians.outputs.size(), 6 * static_cast<size_t>(n) * frames);
    const std::vector<GiNaC::symbol> q_symbols = model.q();
    const Evaluator poses(inline_program(programs.poses), q_symbols, model.default_values());
    const Evaluator jacobians(inline_program(programs.jacobians), q_symbols, model.default_values());
    std::mt19937 e(seed);
    for (int state = 0; state < 25; ++state) {
        SCOPED_TRACE("state " + std::to_string(state));
        VectorXd q(n);
        for (int i = 0; i < n; ++i) q[i] = test::uniform(e, -M_PI, M_PI);
        const std::vector<double> X = poses(std::vector<double>(q.data(), q.data() + n));
        const std::vector<double> Jv = jacobians(std::vector<double>(q.data(), q.data() + n));
        for (size_t k = 0; k < frames; ++k) {
            SCOPED_TRACE("frame " + std::to_string(k));
            MatrixXd pose = MatrixXd::Identity(4, 4);
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) pose(r, c) = X[12 * k + 3 * r + c];
                pose(r, 3) = X[12 * k + 9 + r];
            }
            ASSERT_LT(test::rel_err(pose, MatrixXd(kdl.frame_pose(q, static_cast<int>(k)))), 1e-9) << "pose vs KDL";
            MatrixXd J(6, n);
            for (int c = 0; c < n; ++c)
                for (int r = 0; r < 6; ++r) J(r, c) = Jv[6 * static_cast<size_t>(n) * k + 6 * c + r];
            ASSERT_LT(test::rel_err(J, kdl.frame_jacobian(q, static_cast<int>(k))), 1e-9) << "Jacobian vs KDL";
        }
    }
}

TEST(FrameRecursion, ShippedModelsAgreeWithKdl) {
    for (const char* file : {"two_link_planar.yaml", "three_link_planar.yaml", "cart_spring_pendulum.yaml", "scara.yaml",
                             "puma560.yaml", "gripper.yaml", "torso_two_arms.yaml", "panda.yaml", "kuka_iiwa7.yaml",
                             "ur5.urdf"})
        check_against_kdl(load_any_model(test::model_path(file)), 11u);
}

TEST(FrameRecursion, RandomChainsTreesAndCadChainsAgreeWithKdl) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        check_against_kdl(parse_model(test::random_chain_yaml(seed, 2 + static_cast<int>(seed) % 5), "chain.yaml"), seed);
        check_against_kdl(parse_model(test::random_tree_yaml(seed, 3 + static_cast<int>(seed) % 4), "tree.yaml"), seed);
    }
    check_against_kdl(parse_model(test::random_cad_chain_yaml(2, 7), "cad.yaml"), 2u);
    check_against_kdl(parse_model(test::random_cad_chain_yaml(3, 6, test::CadInertia::Symbolic), "cad.yaml"), 3u);
}

// All frames at once: the sines and cosines of q1 ... q6 once each (q7 moves no
// frame's origin or axis), and well under the operations of the frames one by one
// (at most 3/5 of them; with the geometry symbolic, as here, about 1/2).
TEST(FrameRecursion, KukaPlanSharesAcrossFrames) {
    const Model m = load_any_model(test::model_path("kuka_iiwa7.yaml"));
    const KinematicsPlan plan = plan_kinematics(m, "x", {});
    ASSERT_EQ(plan.frames.size(), 7u);
    EXPECT_EQ(plan.all_jacobians.formulation, "outward recursion over the links");
    EXPECT_EQ(count_operations(plan.all_jacobians.program).calls, 12);
    EXPECT_EQ(count_operations(plan.all_poses.program).calls, 14);
    EXPECT_LT(total_operations(count_operations(plan.all_jacobians.program)),
              total_operations(operations_of(plan.frames, &FramePrograms::jacobian)) * 3 / 5);
    EXPECT_LT(total_operations(count_operations(plan.all_poses.program)),
              total_operations(operations_of(plan.frames, &FramePrograms::pose)) * 3 / 5);
    EXPECT_LE(total_operations(count_operations(plan.all_jacobians.program)), total_operations(plan.all_jacobians.other_operations));
}

}  // namespace
}  // namespace eomgen
