// Kinematic trees (`parent:` naming any earlier link): both derivations agree with
// the numeric Newton–Euler over trees and with KDL's tree solver, and M is sparse
// by structure: M_ij is an exact zero (not a sum that cancels) when neither link of
// i and j carries the other, in Lagrange, Newton–Euler and the composite-rigid-body
// program the C++ emitter may choose.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/composite_rigid_body.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/test_paths.hpp"

namespace {

using namespace eomgen;
using Eigen::VectorXd;

// True when coordinate a's link is an ancestor of (or is) b's link, or the reverse.
bool related(const Model& m, int a, int b) {
    auto carries = [&](int anc, int l) {
        for (; l >= 0; l = m.links[l].parent)
            if (l == anc) return true;
        return false;
    };
    const int la = m.coordinate_links[a], lb = m.coordinate_links[b];
    return carries(la, lb) || carries(lb, la);
}

void check_tree(const std::string& file, int expected_zeros) {
    SCOPED_TRACE(file);
    const Model m = load_model(test::model_path(file));
    const int n = m.dof();
    const Dynamics lag = derive_lagrange(m), ne = derive_newton_euler(m);
    const Program crb = composite_rigid_body_mass_matrix(m);
    int zeros = 0;
    size_t e = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j, ++e) {
            if (related(m, i, j)) continue;
            ++zeros;
            EXPECT_TRUE(lag.M[i][j].is_zero()) << "Lagrange M" << i << j << " = " << lag.M[i][j];
            EXPECT_TRUE(ne.M[i][j].is_zero()) << "Newton-Euler M" << i << j << " = " << ne.M[i][j];
            EXPECT_TRUE(crb.outputs[e].is_zero()) << "CRB M" << i << j << " = " << crb.outputs[e];
        }
    EXPECT_EQ(zeros, expected_zeros);

    const test::NumericModel nm(m);
    const test::KdlOracle kdl(nm);
    const test::DynamicsEvaluator el(m, lag), en(m, ne);
    std::mt19937 rng(17);
    for (int k = 0; k < 100; ++k) {
        const VectorXd q = test::random_vector(rng, n, 1.5), qd = test::random_vector(rng, n, 2),
                       qdd = test::random_vector(rng, n, 3);
        const VectorXd ref = test::inverse_dynamics_full(nm, q, qd, qdd);
        const auto l = el(q, qd, qdd), w = en(q, qd, qdd);
        ASSERT_TRUE(test::close(l.tau, ref, 1e-9)) << "Lagrange tau, state " << k;
        ASSERT_TRUE(test::close(w.tau, ref, 1e-9)) << "Newton-Euler tau, state " << k;
        ASSERT_TRUE(test::close(l.M, test::mass_matrix(nm, q), 1e-9)) << "state " << k;
        ASSERT_TRUE(test::close(l.H, kdl.coriolis(q, qd), 1e-9)) << "KDL H, state " << k;
        ASSERT_TRUE(test::close(l.G, kdl.gravity(q), 1e-9)) << "KDL G, state " << k;
    }
}

TEST(KinematicTree, TorsoWithTwoArms) { check_tree("torso_two_arms.yaml", 4); }
TEST(KinematicTree, GripperWithTwoFingers) { check_tree("gripper.yaml", 1); }

}  // namespace
