// Cross-validation of the two independent numeric references the suite checks the
// symbolic derivation against: the plain Newton–Euler of support/numeric_rne and
// Orocos KDL (support/kdl_oracle). They share nothing but the NumericModel, so
// their agreement — on the shipped models and on random chains and trees — plus
// the energy identities and a closed-form answer make them trustworthy.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "support/compare.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/test_paths.hpp"

namespace {

using eomgen::test::NumericModel;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTol = 1e-9;
constexpr int kStates = 200;

using eomgen::test::rel_err;  // NaN-safe: +inf when anything is not finite

struct State {
    VectorXd q, qd, qdd;
};

State random_state(const NumericModel& m, std::mt19937& e) {
    using eomgen::test::uniform;
    const int n = m.dof();
    State s{VectorXd(n), VectorXd(n), VectorXd(n)};
    for (int i = 0; i < n; ++i) {
        const bool prismatic = m.links[m.coordinate_links[i]].type == eomgen::JointType::Prismatic;
        s.q[i] = prismatic ? uniform(e, -1.0, 1.0) : uniform(e, -M_PI, M_PI);
        s.qd[i] = uniform(e, -2.0, 2.0);
        s.qdd[i] = uniform(e, -3.0, 3.0);
    }
    return s;
}

// Everything the references must agree on, at kStates random states.
void cross_validate(const NumericModel& m, unsigned seed, bool require_pd) {
    namespace t = eomgen::test;
    SCOPED_TRACE("model " + m.name);
    const eomgen::test::KdlOracle kdl(m);
    std::mt19937 e(seed);
    const int n = m.dof();
    for (int k = 0; k < kStates; ++k) {
        const State s = random_state(m, e);
        SCOPED_TRACE("state " + std::to_string(k));

        if (k % 10 == 0) {  // forward kinematics
            const auto poses = t::forward_kinematics(m, s.q);
            const auto frames = kdl.link_frames(s.q);
            for (size_t i = 0; i < poses.size(); ++i) {
                ASSERT_LT((poses[i].R - frames[i].linear()).norm(), kTol) << "R of " << m.links[i].name;
                ASSERT_LT((poses[i].origin - frames[i].translation()).norm(), kTol) << "origin of " << m.links[i].name;
                ASSERT_LT((poses[i].com - frames[i] * m.links[i].com).norm(), kTol) << "com of " << m.links[i].name;
            }
        }
        const VectorXd tau = t::rne(m, s.q, s.qd, s.qdd);
        const MatrixXd M = t::mass_matrix(m, s.q);
        const VectorXd H = t::bias(m, s.q, s.qd);
        const VectorXd G = t::gravity(m, s.q);
        ASSERT_LT(rel_err(tau, kdl.inverse_dynamics(s.q, s.qd, s.qdd)), kTol) << "tau";
        ASSERT_LT(rel_err(M, kdl.mass_matrix(s.q)), kTol) << "M";
        ASSERT_LT(rel_err(H, kdl.coriolis(s.q, s.qd)), kTol) << "H";
        ASSERT_LT(rel_err(G, kdl.gravity(s.q)), kTol) << "G";
        // The decomposition tau = M qdd + H + G itself.
        ASSERT_LT(rel_err(M * s.qdd + H + G, tau), kTol) << "M qdd + H + G";

        // M symmetric, positive definite (semi-definite where parts are massless).
        ASSERT_LT((M - M.transpose()).norm() / std::max(1.0, M.norm()), 1e-12) << "M symmetric";
        const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(M);
        const double lmin = eig.eigenvalues().minCoeff();
        const double lmax = std::max(1.0, eig.eigenvalues().maxCoeff());
        if (require_pd) {
            ASSERT_GT(lmin, 1e-9 * lmax) << "M positive definite";
        } else {
            ASSERT_GT(lmin, -1e-9 * lmax) << "M positive semi-definite";
        }

        // Kinetic energy from the link velocities = 1/2 qd^T M qd.
        const double T = t::kinetic_energy(m, s.q, s.qd);
        ASSERT_NEAR(T, 0.5 * s.qd.dot(M * s.qd), kTol * std::max(1.0, std::abs(T))) << "kinetic energy";

        // G + springs = dV/dq by central differences.
        if (k % 4 == 0) {
            const VectorXd dV = G + t::spring_forces(m, s.q);
            VectorXd fd(n);
            const double h = 1e-5;
            for (int i = 0; i < n; ++i) {
                VectorXd qp = s.q, qm = s.q;
                qp[i] += h;
                qm[i] -= h;
                fd[i] = (t::potential_energy(m, qp) - t::potential_energy(m, qm)) / (2 * h);
            }
            ASSERT_LT(rel_err(fd, dV), 1e-6) << "dV/dq\n fd: " << fd.transpose() << "\n G+K: " << dV.transpose();
        }
        // The damping term is b qd, and the full inverse dynamics adds it and the springs.
        const VectorXd full = t::inverse_dynamics_full(m, s.q, s.qd, s.qdd);
        ASSERT_LT(rel_err(full - tau - t::spring_forces(m, s.q), t::damping_forces(m, s.qd)), 1e-12);
        if (require_pd && k % 10 == 0) {
            ASSERT_LT(rel_err(t::forward_dynamics(m, s.q, s.qd, full), s.qdd), 1e-8) << "forward dynamics";
        }
    }
}

const std::vector<std::string> kModels = {"two_link_planar", "two_link_general", "cart_spring_pendulum",
                                          "three_link_planar", "scara", "puma560"};

// A missing model file is a failure naming it, not a skipped model.
TEST(Oracle, ShippedModels) {
    for (const auto& name : kModels) {
        const std::string path = eomgen::test::model_path(name + ".yaml");
        if (!std::filesystem::exists(path)) {
            ADD_FAILURE() << "missing model file " << path;
            continue;
        }
        SCOPED_TRACE(path);
        eomgen::Model model;
        ASSERT_NO_THROW(model = eomgen::load_model(path));
        const NumericModel m(model);
        cross_validate(m, 1234, !m.has_massless_link());
    }
}

TEST(Oracle, BuiltinModel) {
    const NumericModel m(eomgen::builtin_model());
    cross_validate(m, 99, true);
}

TEST(Oracle, RandomChains) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const int n = 2 + static_cast<int>(seed % 6);  // 2..7 joints
        const std::string yaml = eomgen::test::random_chain_yaml(seed, n);
        SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + yaml);
        eomgen::Model model;
        ASSERT_NO_THROW(model = eomgen::parse_model(yaml, "<random chain>"));
        EXPECT_EQ(model.dof(), n);
        const NumericModel m(model);
        ASSERT_TRUE(m.is_chain());
        cross_validate(m, seed, true);
    }
}

TEST(Oracle, RandomTrees) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const int n = 3 + static_cast<int>(seed % 5);
        const std::string yaml = eomgen::test::random_tree_yaml(seed, n);
        SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + yaml);
        eomgen::Model model;
        ASSERT_NO_THROW(model = eomgen::parse_model(yaml, "<random tree>"));
        const NumericModel m(model);
        ASSERT_FALSE(m.is_chain());
        cross_validate(m, 100 + seed, true);
    }
}

TEST(Oracle, RandomChainsAreDeterministicAndUseEveryFeature) {
    EXPECT_EQ(eomgen::test::random_chain_yaml(7, 5), eomgen::test::random_chain_yaml(7, 5));
    EXPECT_NE(eomgen::test::random_chain_yaml(7, 5), eomgen::test::random_chain_yaml(8, 5));
    std::string all;
    for (unsigned seed = 1; seed <= 20; ++seed) all += eomgen::test::random_chain_yaml(seed, 2 + seed % 6);
    for (const char* feature : {"type: prismatic", "type: fixed", "dh:", "mdh:", "rpy:", "axis:", "spring:",
                                "damping:", "ixy:", "*L"})
        EXPECT_NE(all.find(feature), std::string::npos) << feature;
}

// Parameter overrides reach the numeric model; a missing value is an error.
TEST(Oracle, ParameterOverrides) {
    const eomgen::Model model = eomgen::builtin_model();
    const NumericModel m(model, {{"m2", 2.5}, {"L1", 0.7}});
    EXPECT_DOUBLE_EQ(m.links[1].mass, 2.5);
    EXPECT_DOUBLE_EQ(m.links[1].pre.translation().x(), 0.7);
    EXPECT_DOUBLE_EQ(m.links[0].com.x(), 0.35);
    EXPECT_THROW(NumericModel(model, {{"nope", 1.0}}), std::invalid_argument);
    const eomgen::Model open = eomgen::parse_model(R"(name: open
parameters: {m: ~, g: 9.81}
links:
  - {name: l1, joint: {name: q1}, mass: m, com: [1, 0, 0]}
)",
                                                   "<open>");
    EXPECT_THROW(NumericModel{open}, std::runtime_error);
    EXPECT_NO_THROW(NumericModel(open, {{"m", 1.0}}));
}

// Lecture 1's closed form for the planar 2R arm with slender uniform links.
TEST(Oracle, TwoLinkPlanarClosedForm) {
    const std::string path = eomgen::test::model_path("two_link_planar.yaml");
    if (!std::filesystem::exists(path)) FAIL() << "missing model file " << path;
    const eomgen::Model model = eomgen::load_model(path);
    for (const auto& overrides : std::vector<std::map<std::string, double>>{
             {}, {{"m1", 2.0}, {"m2", 0.7}, {"L1", 1.3}, {"L2", 0.8}, {"g", 9.0}}}) {
        const NumericModel m(model, overrides);
        const double m1 = m.parameters.at("m1"), m2 = m.parameters.at("m2");
        const double L1 = m.parameters.at("L1"), L2 = m.parameters.at("L2"), g = m.parameters.at("g");
        const eomgen::test::KdlOracle kdl(m);
        std::mt19937 e(5);
        for (int k = 0; k < 50; ++k) {
            const double t1 = eomgen::test::uniform(e, -M_PI, M_PI), t2 = eomgen::test::uniform(e, -M_PI, M_PI);
            const VectorXd q = (VectorXd(2) << t1, t2).finished();
            MatrixXd M(2, 2);
            M(0, 0) = (m1 / 3 + m2) * L1 * L1 + m2 * L1 * L2 * std::cos(t2) + m2 * L2 * L2 / 3;
            M(0, 1) = M(1, 0) = m2 * (L1 * L2 * std::cos(t2) / 2 + L2 * L2 / 3);
            M(1, 1) = m2 * L2 * L2 / 3;
            VectorXd G(2);
            G[0] = (m1 / 2 + m2) * g * L1 * std::cos(t1) + m2 * g * L2 * std::cos(t1 + t2) / 2;
            G[1] = m2 * g * L2 * std::cos(t1 + t2) / 2;
            const VectorXd qd = (VectorXd(2) << eomgen::test::uniform(e, -2, 2), eomgen::test::uniform(e, -2, 2)).finished();
            VectorXd H(2);
            const double h = m2 * L1 * L2 * std::sin(t2) / 2;
            H[0] = -h * (2 * qd[0] * qd[1] + qd[1] * qd[1]);
            H[1] = h * qd[0] * qd[0];
            EXPECT_LT(rel_err(eomgen::test::mass_matrix(m, q), M), 1e-12);
            EXPECT_LT(rel_err(eomgen::test::gravity(m, q), G), 1e-12);
            EXPECT_LT(rel_err(eomgen::test::bias(m, q, qd), H), 1e-12);
            EXPECT_LT(rel_err(kdl.mass_matrix(q), M), 1e-12);
            EXPECT_LT(rel_err(kdl.gravity(q), G), 1e-12);
        }
    }
}

}  // namespace
