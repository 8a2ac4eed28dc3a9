// The derivation document's plan (src/planning/document_plan.hpp): which steps a
// document shows, and the per-link motion of the Newton–Euler steps, checked against
// the numeric forward kinematics (support/numeric_rne.hpp) along a trajectory
// q(t) = q + q̇ t + q̈ t²/2 by central differences.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model_loader.hpp"
#include "planning/document_plan.hpp"
#include "support/compare.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

Vector3d value(const Vec3& v, const GiNaC::exmap& at) {
    return {test::evaluate(v[0], at), test::evaluate(v[1], at), test::evaluate(v[2], at)};
}

Vector3d unskew(const Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

TEST(DocumentPlan, LagrangeDocumentsShowTheLinkEnergiesOfSmallModelsOnly) {
    const Model two = load_model(test::model_path("two_link_planar.yaml"));
    const Dynamics d = derive_lagrange(two);
    const DocumentPlan plan = plan_document(two, d);
    EXPECT_TRUE(latex_shows_steps(two, d));
    ASSERT_TRUE(plan.shows_lagrange_steps());
    EXPECT_FALSE(plan.shows_newton_euler_steps());
    ASSERT_EQ(plan.energies.size(), two.links.size());
    GiNaC::ex T = 0, V = 0;
    for (const auto& e : plan.energies) {
        T += e.T;
        V += e.V;
    }
    EXPECT_TRUE((T - d.T).expand().is_zero());
    EXPECT_TRUE((V - d.V).expand().is_zero());

    const Model puma = load_model(test::model_path("puma560.yaml"));
    const DocumentPlan large = plan_document(puma, derive_lagrange(puma));
    EXPECT_FALSE(large.shows_lagrange_steps());
    EXPECT_FALSE(large.shows_newton_euler_steps());
    const Model scara = load_model(test::model_path("scara.yaml"));  // 4 coordinates: results only
    EXPECT_FALSE(plan_document(scara, derive_newton_euler(scara)).shows_newton_euler_steps());
}

TEST(DocumentPlan, NewtonEulerLinkMotionAgreesWithNumericKinematics) {
    for (const char* file : {"two_link_planar.yaml", "three_link_planar.yaml", "cart_spring_pendulum.yaml"}) {
        SCOPED_TRACE(file);
        const Model m = load_model(test::model_path(file));
        const int n = m.dof();
        const DocumentPlan plan = plan_document(m, derive_newton_euler(m));
        ASSERT_TRUE(plan.shows_newton_euler_steps());
        EXPECT_FALSE(plan.shows_lagrange_steps());
        ASSERT_EQ(plan.motion.size(), m.links.size());
        const test::NumericModel nm(m);
        std::mt19937 rng(11);
        for (int k = 0; k < 10; ++k) {
            const VectorXd q = test::random_vector(rng, n, 1.5), qd = test::random_vector(rng, n, 1.0),
                           qdd = test::random_vector(rng, n, 2.0);
            GiNaC::exmap at = test::parameter_values(m);
            for (int i = 0; i < n; ++i) {
                at[m.q()[i]] = q[i];
                at[m.qd()[i]] = qd[i];
                at[m.qdd()[i]] = qdd[i];
            }
            const double h = 1e-4;
            auto pose = [&](double t) { return test::forward_kinematics(nm, q + qd * t + qdd * (t * t / 2)); };
            const auto before = pose(-h), now = pose(0), after = pose(h);
            const auto before2 = pose(-2 * h), after2 = pose(2 * h);
            for (size_t l = 0; l < m.links.size(); ++l) {
                SCOPED_TRACE(m.links[l].name);
                const Matrix3d Rdot = (after[l].R - before[l].R) / (2 * h);
                const Vector3d omega = unskew(Rdot * now[l].R.transpose());
                // ω̇ from ω at ±h (each by central differences of R).
                auto omega_at = [&](const test::LinkPose& a, const test::LinkPose& b, const test::LinkPose& c) {
                    return unskew((c.R - a.R) / (2 * h) * b.R.transpose());
                };
                const Vector3d omega_dot =
                    (omega_at(now[l], after[l], after2[l]) - omega_at(before2[l], before[l], now[l])) / (2 * h);
                const Vector3d acceleration = (after[l].com - 2 * now[l].com + before[l].com) / (h * h);
                EXPECT_TRUE(test::close(value(plan.motion[l].omega, at), omega, 1e-7));
                EXPECT_TRUE(test::close(value(plan.motion[l].omega_dot, at), omega_dot, 1e-5));
                EXPECT_TRUE(test::close(value(plan.motion[l].acceleration, at), acceleration, 1e-5));
            }
        }
    }
}

}  // namespace
}  // namespace eomgen
