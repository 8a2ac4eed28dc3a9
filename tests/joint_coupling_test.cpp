// Coupled joints (src/model/joint_coupling.cpp): a model with `mimic:` joints
// (tests/coupling/coupled_hand.yaml) is checked against the same model with every
// joint free (full_hand.yaml, the full tree), evaluated by
// the independent numeric Newton–Euler (support/numeric_rne) at q_all = S q + c and
// reduced by the coupling's Jacobian S, written out here by hand:
//   M_r = Sᵀ M S,  H_r = Sᵀ H,  G_r = Sᵀ G,  τ_r = Sᵀ τ,  J_r = J S.
// Both derivations (Lagrange and Newton–Euler), the programs the generated code is
// written from (composite-body M, Newton–Euler τ, frame poses and Jacobians, the
// regressor), the errors at their line, and the program's outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>

#include "dynamics/base_parameters.hpp"
#include "dynamics/composite_rigid_body.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "dynamics/regressor.hpp"
#include "kinematics/frame_recursion.hpp"
#include "model/model_loader.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/program_values.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"
#include "coupling/coupled_hand.hpp"

namespace {

using namespace eomgen;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::string model_path(bool coupled) {
    return test::source_dir() + "/tests/coupling/" + (coupled ? "coupled_hand.yaml" : "full_hand.yaml");
}
std::string model_text(bool coupled) { return test::read_file(model_path(coupled)); }

double rel(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

constexpr double kTol = 1e-10;

struct Fixture : ::testing::Test {
    Model coupled = parse_model(model_text(true), model_path(true));
    Model full = parse_model(model_text(false), model_path(false));
    test::NumericModel reference{full};
    const test::CoupledHand k;
    std::mt19937 rng{2026};

    struct State {
        VectorXd q, qd, qdd;
    };
    State random_state() {
        return {test::random_vector(rng, 4, 1.5), test::random_vector(rng, 4, 2), test::random_vector(rng, 4, 3)};
    }
    // The program's inputs at a state: the coupled model's coordinates and parameters.
    GiNaC::exmap point(const State& s) const {
        GiNaC::exmap p = coupled.default_values();
        const auto q = coupled.q(), qd = coupled.qd(), qdd = coupled.qdd();
        for (int i = 0; i < 4; ++i) {
            p[q[i]] = s.q(i);
            p[qd[i]] = s.qd(i);
            p[qdd[i]] = s.qdd(i);
        }
        return p;
    }
};

// full_hand.yaml is coupled_hand.yaml without its mimics (and its comment, its name).
TEST(JointCoupling, TheFullModelIsTheCoupledOneWithEveryJointFree) {
    auto body = [](std::string s) { return s.substr(s.find("links:")); };
    const std::string stripped = std::regex_replace(body(model_text(true)), std::regex(", mimic: \\{[^}]*\\}"), "");
    EXPECT_EQ(stripped, body(model_text(false)));
}

TEST_F(Fixture, ResolvesTheCouplingsToTheLeadingCoordinates) {
    ASSERT_EQ(coupled.dof(), 4);
    ASSERT_EQ(full.dof(), 8);
    std::vector<std::string> names;
    for (int i = 0; i < coupled.dof(); ++i) names.push_back(coupled.coordinate(i).name);
    EXPECT_EQ(names, (std::vector<std::string>{"j1", "j2", "wrist", "left"}));
    EXPECT_EQ(coupled.couplings_text(), "j3 = -j2 + 0.3127, right = left + 0.0021, ta = 2*wrist, tb = -wrist + 0.1");
    const JointDrive tb = coupled.drive(7);
    EXPECT_EQ(tb.index, 2);
    EXPECT_TRUE(tb.scale.is_equal(-1));
}

// Both derivations against the full tree reduced by S.
TEST_F(Fixture, ReducedDynamicsAreTheFullTreesReducedByTheCoupling) {
    for (Method method : {Method::Lagrange, Method::NewtonEuler}) {
        SCOPED_TRACE(method == Method::Lagrange ? "Lagrange" : "Newton-Euler");
        const Dynamics d = method == Method::Lagrange ? derive_lagrange(coupled) : derive_newton_euler(coupled);
        const test::DynamicsEvaluator e(coupled, d);
        for (int n = 0; n < 40; ++n) {
            const State s = random_state();
            const VectorXd q = k.S * s.q + k.c, qd = k.S * s.qd, qdd = k.S * s.qdd;
            const auto v = e(s.q, s.qd, s.qdd);
            const MatrixXd M = k.S.transpose() * test::mass_matrix(reference, q) * k.S;
            ASSERT_LT(rel(v.M, M), kTol) << "M, state " << n;
            ASSERT_LT(rel(v.G, k.S.transpose() * test::gravity(reference, q)), kTol) << "G, state " << n;
            ASSERT_LT(rel(v.H, k.S.transpose() * test::bias(reference, q, qd)), kTol) << "H, state " << n;
            ASSERT_LT(rel(v.tau, k.S.transpose() * test::rne(reference, q, qd, qdd)), kTol) << "tau, state " << n;
            ASSERT_LT(rel(v.C * s.qd, v.H), kTol) << "C qd = H, state " << n;
            ASSERT_NEAR(v.T, test::kinetic_energy(reference, q, qd), kTol * (1 + std::fabs(v.T))) << "T, state " << n;
            ASSERT_NEAR(v.V, test::potential_energy(reference, q), kTol * (1 + std::fabs(v.V))) << "V, state " << n;
            // M positive definite, as the reduced M of a tree with mass on every joint is.
            ASSERT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(v.M).eigenvalues().minCoeff(), 0) << "state " << n;
        }
    }
}

// What the generated code is written from: M by composite bodies, τ by Newton–Euler,
// the regressor, the frames' poses and Jacobians (against central differences of the
// full tree's forward kinematics along the reduced coordinates).
TEST_F(Fixture, ProgramsOfTheGeneratedCodeAgreeWithTheFullTree) {
    const Program M_program = composite_rigid_body_mass_matrix(coupled);
    const Program tau_program = newton_euler_tau_program(coupled);
    const Program Y_program = standard_regressor_program(coupled);
    const ExVector theta = standard_values(standard_regressor(coupled));
    const FrameRecursionPrograms frames = frame_recursion_programs(coupled, "_f");
    const GiNaC::exmap defaults = coupled.default_values();
    const size_t nl = coupled.links.size();
    ASSERT_EQ(frames.poses.outputs.size(), 12 * nl);
    ASSERT_EQ(frames.jacobians.outputs.size(), 24 * nl);
    for (int n = 0; n < 10; ++n) {
        const State s = random_state();
        const VectorXd q = k.S * s.q + k.c, qd = k.S * s.qd, qdd = k.S * s.qdd;
        const GiNaC::exmap at = point(s);
        const MatrixXd M_ref = k.S.transpose() * test::mass_matrix(reference, q) * k.S;
        const std::vector<double> m = test::program_values(M_program, at);
        size_t e = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j <= i; ++j, ++e) ASSERT_NEAR(m[e], M_ref(i, j), kTol * (1 + M_ref.norm())) << i << j;
        const VectorXd tau_ref = k.S.transpose() * test::rne(reference, q, qd, qdd);
        const std::vector<double> tau = test::program_values(tau_program, at);
        const std::vector<double> Y = test::program_values(Y_program, at);
        const size_t cols = theta.size();
        ASSERT_EQ(Y.size(), 4 * cols);
        for (int i = 0; i < 4; ++i) {
            ASSERT_NEAR(tau[i], tau_ref(i), kTol * (1 + tau_ref.norm())) << "tau_" << i;
            double y_theta = 0;
            for (size_t c = 0; c < cols; ++c) y_theta += Y[i * cols + c] * test::evaluate(theta[c], defaults);
            ASSERT_NEAR(y_theta, tau_ref(i), 1e-9 * (1 + tau_ref.norm())) << "Y theta, row " << i;
        }
        const std::vector<double> pose = test::program_values(frames.poses, at);
        const std::vector<double> jac = test::program_values(frames.jacobians, at);
        const auto X = test::forward_kinematics(reference, q);
        const double h = 1e-6;
        for (size_t l = 0; l < nl; ++l) {
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) ASSERT_NEAR(pose[12 * l + 3 * r + c], X[l].R(r, c), 1e-12) << "R, link " << l;
                ASSERT_NEAR(pose[12 * l + 9 + r], X[l].origin(r), 1e-12) << "p, link " << l;
            }
            for (int j = 0; j < 4; ++j) {
                VectorXd up = s.q, down = s.q;
                up(j) += h;
                down(j) -= h;
                const auto Xu = test::forward_kinematics(reference, k.S * up + k.c);
                const auto Xd = test::forward_kinematics(reference, k.S * down + k.c);
                const Eigen::Vector3d v = (Xu[l].origin - Xd[l].origin) / (2 * h);
                const Eigen::Matrix3d W = (Xu[l].R - Xd[l].R) / (2 * h) * X[l].R.transpose();
                const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
                for (int r = 0; r < 3; ++r) {
                    ASSERT_NEAR(jac[24 * l + 6 * j + r], v(r), 1e-7) << "Jv, link " << l << ", column " << j;
                    ASSERT_NEAR(jac[24 * l + 6 * j + 3 + r], w(r), 1e-7) << "Jw, link " << l << ", column " << j;
                }
            }
        }
    }
}

// The base parameters of the coupled hand: as many as the rank of its regressor
// stacked over random states (the coupling makes fewer parameters identifiable than
// the full tree has), and Y_base π_base reproduces τ of the full tree reduced.
TEST_F(Fixture, BaseParametersAreTheRankOfTheReducedRegressor) {
    const Regressor r = standard_regressor(coupled);
    const BaseParameters b = base_parameters(coupled, r);
    const Program Y_program = standard_regressor_program(coupled);
    const size_t cols = r.standard.size();
    constexpr int states = 24;
    MatrixXd W(4 * states, cols);
    for (int n = 0; n < states; ++n) {
        const std::vector<double> Y = test::program_values(Y_program, point(random_state()));
        for (int i = 0; i < 4; ++i)
            for (size_t c = 0; c < cols; ++c) W(4 * n + i, static_cast<Eigen::Index>(c)) = Y[i * cols + c];
    }
    Eigen::JacobiSVD<MatrixXd> svd(W);
    const VectorXd sv = svd.singularValues();
    int rank = 0;
    for (Eigen::Index k = 0; k < sv.size(); ++k) rank += sv(k) > 1e-9 * sv(0);
    EXPECT_EQ(static_cast<int>(b.parameters.size()), rank);
    // Y_base is the columns `independent` of Y; π_base a combination of the standard
    // parameters, here at their values.
    GiNaC::exmap values;
    for (const auto& sp : r.standard) values[sp.symbol] = test::evaluate(sp.value, coupled.default_values());
    std::vector<double> pi_base;
    for (const auto& e : b.parameters) pi_base.push_back(test::evaluate(e, values));
    for (int n = 0; n < 5; ++n) {
        const State s = random_state();
        const std::vector<double> Y = test::program_values(Y_program, point(s));
        const VectorXd tau = k.S.transpose() * test::rne(reference, k.S * s.q + k.c, k.S * s.qd, k.S * s.qdd);
        for (int i = 0; i < 4; ++i) {
            double y = 0;
            for (size_t c = 0; c < pi_base.size(); ++c)
                y += Y[i * cols + static_cast<size_t>(b.independent[c])] * pi_base[c];
            ASSERT_NEAR(y, tau(i), 1e-8 * (1 + tau.norm())) << "row " << i << ", state " << n;
        }
    }
}

// The errors, each at the mimic's line and column.
TEST(JointCoupling, BadCouplingsAreRefusedWhereTheyAreWritten) {
    auto expect_error = [](const std::string& mimic, const std::string& extra, int line, const std::string& text) {
        SCOPED_TRACE(mimic + extra);
        const std::string yaml = "name: m\nlinks:\n"
                                 "  - name: a\n    joint: {name: qa}\n    mass: 1\n"
                                 "  - name: b\n    joint: {name: qb" + extra + ", mimic: " + mimic + "}\n    mass: 1\n";
        try {
            parse_model(yaml, "m.yaml");
            FAIL() << "accepted";
        } catch (const ModelError& e) {
            EXPECT_EQ(e.where().line, line) << e.what();
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    };
    expect_error("{joint: qz}", "", 7, "joint 'qb' mimics 'qz', which is no moving joint of the model");
    expect_error("{joint: qb}", "", 7, "joint 'qb' mimics 'qb', itself");
    expect_error("{joint: qa, multiplier: 0}", "", 7, "with multiplier 0");
    expect_error("{joint: qa, multiplier: x}", "", 7, "unknown name 'x'");
    expect_error("{joint: qa}", ", spring: 3", 7, "has a spring: give it to the leading joint");
    expect_error("{multiplier: 2}", "", 7, "mimic has no 'joint'");
    expect_error("{joint: qa, gain: 2}", "", 7, "gain");
    const std::string cycle = "name: m\nlinks:\n"
                              "  - name: a\n    joint: {name: qa, mimic: {joint: qb}}\n    mass: 1\n"
                              "  - name: b\n    joint: {name: qb, mimic: {joint: qa}}\n    mass: 1\n";
    try {
        parse_model(cycle, "m.yaml");
        FAIL() << "accepted a cycle";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find("lead back to it (a cycle)"), std::string::npos) << e.what();
    }
    const std::string fixed = "name: m\nlinks:\n"
                              "  - name: a\n    joint: {name: qa}\n    mass: 1\n"
                              "  - name: b\n    joint: {type: fixed, mimic: {joint: qa}}\n    mass: 1\n";
    EXPECT_THROW(parse_model(fixed, "m.yaml"), ModelError);
}

// Locking a leader fixes its followers where the coupling puts them; locking a
// follower leaves its leader free. Both against the full tree.
TEST_F(Fixture, LockingALeaderFixesItsFollowers) {
    ModelOptions lock;
    lock.locks = {"wrist=0.4"};
    const Model locked = load_any_model(model_path(true), {}, lock);
    ASSERT_EQ(locked.dof(), 3);  // j1 j2 left
    EXPECT_EQ(locked.couplings_text(), "j3 = -j2 + 0.3127, right = left + 0.0021");
    const test::DynamicsEvaluator e(locked, derive_lagrange(locked));
    // Reduced S: columns j1 j2 left; ta = 0.8, tb = -0.4 + 0.1.
    MatrixXd S = MatrixXd::Zero(8, 3);
    VectorXd c = VectorXd::Zero(8);
    S(0, 0) = 1, S(1, 1) = 1, S(2, 1) = -1, c(2) = 0.3127, c(3) = 0.4, S(4, 2) = 1, S(5, 2) = 1, c(5) = 0.0021;
    c(6) = 0.8, c(7) = -0.3;
    for (int n = 0; n < 20; ++n) {
        const VectorXd q = test::random_vector(rng, 3, 1.5), qd = test::random_vector(rng, 3, 2),
                       qdd = test::random_vector(rng, 3, 3);
        const VectorXd tau = S.transpose() * test::rne(reference, S * q + c, S * qd, S * qdd);
        ASSERT_LT(rel(e(q, qd, qdd).tau, tau), kTol) << "state " << n;
    }
}

// The program: the summary lists the couplings, the JSON's coordinates are the
// independent ones and "coupled" gives each joint's leader, multiplier and offset.
TEST(JointCoupling, SummaryAndJsonReportTheIndependentCoordinates) {
    const std::filesystem::path dir = test::make_temp_dir("eomgen_joint_coupling_json");
    const std::string path = model_path(true), json = (dir / "out.json").string();
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path + "' --json '" + json + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("4 coordinates: j1 j2 wrist left"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("coupled joints (mimic; no coordinates of their own, their torques are in their leaders' "
                            "rows): j3 = -j2 + 0.3127, right = left + 0.0021, ta = 2*wrist, tb = -wrist + 0.1"),
              std::string::npos)
        << r.output;
    const std::string text = test::read_file(json);
    EXPECT_NE(text.find("\"coordinates\": [\n    \"j1\",\n    \"j2\",\n    \"wrist\",\n    \"left\"\n  ]"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("{\n      \"joint\": \"tb\",\n      \"leader\": \"wrist\",\n      \"multiplier\": -1.0,\n"
                        "      \"offset\": 0.1\n    }"),
              std::string::npos)
        << text;
    std::filesystem::remove_all(dir);
}

}  // namespace
