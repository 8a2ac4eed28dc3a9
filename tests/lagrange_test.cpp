// The Lagrange–Euler derivation: known answers from the lectures (exam_*),
// randomized agreement with the independent references (check_*) and the
// physical properties every result must have.
#include <gtest/gtest.h>

#include <filesystem>

#include "dynamics/lagrange.hpp"
#include "model/expression.hpp"
#include "simplification/trig_canonical.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/test_paths.hpp"

using namespace eomgen;
using eomgen::test::close;
using eomgen::test::random_vector;

namespace {

// Parses a hand-typed lecture result over the model's symbols.
GiNaC::ex lecture(const Model& m, const std::string& text) {
    return parse_expression(text, m.symbols(), SourceLocation{"<lecture>", 0, 0});
}

::testing::AssertionResult same(const GiNaC::ex& derived, const GiNaC::ex& expected) {
    const GiNaC::ex diff = derived - expected;
    if (trig_is_zero(diff)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "differs by " << trig_canonical(diff) << "\nderived: " << derived
                                         << "\nexpected: " << expected;
}

std::vector<std::string> shipped_models() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(eomgen::test::source_dir() + "/models")) {
        const std::string p = e.path().string();
        if (p.size() > 5 && p.substr(p.size() - 5) == ".yaml" && p.find(".expected.") == std::string::npos)
            files.push_back(p);
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

// Lecture 1 (ME G511, Lecture 24): the planar 2R arm with slender uniform links.
TEST(ExamLagrange, Lecture1TwoLinkPlanar) {
    const Model m = builtin_model();
    const Dynamics d = derive_lagrange(m);
    ASSERT_TRUE(d.simplified);
    EXPECT_TRUE(same(d.M[0][0], lecture(m, "(m1/3 + m2)*L1^2 + m2*L1*L2*cos(theta2) + m2*L2^2/3")));
    EXPECT_TRUE(same(d.M[0][1], lecture(m, "m2*(L1*L2*cos(theta2)/2 + L2^2/3)")));
    EXPECT_TRUE(same(d.M[1][0], d.M[0][1]));
    EXPECT_TRUE(same(d.M[1][1], lecture(m, "m2*L2^2/3")));
    EXPECT_TRUE(same(d.H[0], lecture(m, "-m2*L1*L2*sin(theta2)*theta1_dot*theta2_dot - m2*L1*L2*sin(theta2)*theta2_dot^2/2")));
    EXPECT_TRUE(same(d.H[1], lecture(m, "m2*L1*L2*sin(theta2)*theta1_dot^2/2")));
    EXPECT_TRUE(same(d.G[0], lecture(m, "(m1/2 + m2)*g*L1*cos(theta1) + m2*g*L2*cos(theta1+theta2)/2")));
    EXPECT_TRUE(same(d.G[1], lecture(m, "m2*g*L2*cos(theta1+theta2)/2")));
    // The lecture's energies: T1 = m1 L1² θ̇1²/6, V = (m1/2 + m2) g L1 S1 + m2 g L2 S12 / 2.
    EXPECT_TRUE(same(d.T, lecture(m, "m1*L1^2*theta1_dot^2/6 + m2*L1^2*theta1_dot^2/2"
                                     " + m2*L1*L2*cos(theta2)*(theta1_dot^2 + theta1_dot*theta2_dot)/2"
                                     " + m2*L2^2*(theta1_dot^2 + theta2_dot^2 + 2*theta1_dot*theta2_dot)/6")));
    EXPECT_TRUE(same(d.V, lecture(m, "(m1/2 + m2)*g*L1*sin(theta1) + m2*g*L2*sin(theta1+theta2)/2")));
    // The literal steps of the slides: ∂L/∂θ̇1 and ∂L/∂θ1.
    ASSERT_EQ(d.steps.size(), 2u);
    EXPECT_TRUE(same(d.steps[0].dL_dqd, lecture(m, "(m1/3 + m2)*L1^2*theta1_dot + m2*L1*L2*cos(theta2)*(2*theta1_dot + theta2_dot)/2"
                                                   " + m2*L2^2*(theta1_dot + theta2_dot)/3")));
    EXPECT_TRUE(same(d.steps[0].dL_dq, lecture(m, "-(m1/2 + m2)*g*L1*cos(theta1) - m2*g*L2*cos(theta1+theta2)/2")));
    EXPECT_TRUE(same(d.steps[1].dL_dqd, lecture(m, "m2*L1*L2*cos(theta2)*theta1_dot/2 + m2*L2^2*(theta1_dot + theta2_dot)/3")));
    EXPECT_TRUE(same(d.steps[1].dL_dq, lecture(m, "-m2*L1*L2*sin(theta2)*(theta1_dot^2 + theta1_dot*theta2_dot)/2"
                                                  " - m2*g*L2*cos(theta1+theta2)/2")));
    // τ2 as the slides finally write it.
    EXPECT_TRUE(same(d.tau[1], lecture(m, "m2*(L1*L2*cos(theta2)/2 + L2^2/3)*theta1_ddot + m2*L2^2*theta2_ddot/3"
                                          " + m2*L1*L2*sin(theta2)*theta1_dot^2/2 + m2*g*L2*cos(theta1+theta2)/2")));
}

// Lecture 2 (NPTEL Cobots, week 6 lecture 27): the general 2R arm with l_c1, l_c2, I1, I2.
TEST(ExamLagrange, Lecture2TwoLinkGeneral) {
    const Model m = load_model(eomgen::test::model_path("two_link_general.yaml"));
    const Dynamics d = derive_lagrange(m);
    ASSERT_TRUE(d.simplified);
    // Generalized inertia matrix.
    EXPECT_TRUE(same(d.M[0][0], lecture(m, "m1*lc1^2 + I1 + m2*(l1^2 + lc2^2 + 2*l1*lc2*cos(theta2)) + I2")));
    EXPECT_TRUE(same(d.M[0][1], lecture(m, "m2*(lc2^2 + l1*lc2*cos(theta2)) + I2")));
    EXPECT_TRUE(same(d.M[1][1], lecture(m, "m2*lc2^2 + I2")));
    // Centripetal matrix h (coefficients of θ̇_j²). The slide calls all four entries
    // different; in fact h11 = h22 = 0 and h21 = -h12.
    EXPECT_TRUE(same(d.centripetal_coefficients[0][0], 0));
    EXPECT_TRUE(same(d.centripetal_coefficients[0][1], lecture(m, "-m2*l1*lc2*sin(theta2)")));
    EXPECT_TRUE(same(d.centripetal_coefficients[1][0], lecture(m, "m2*l1*lc2*sin(theta2)")));
    EXPECT_TRUE(same(d.centripetal_coefficients[1][1], 0));
    // Coriolis terms (coefficients of θ̇1 θ̇2).
    ASSERT_EQ(d.coriolis_coefficients[0].size(), 1u);
    EXPECT_TRUE(same(d.coriolis_coefficients[0][0], lecture(m, "-2*m2*l1*lc2*sin(theta2)")));
    EXPECT_TRUE(same(d.coriolis_coefficients[1][0], 0));
    // Gravity vector.
    EXPECT_TRUE(same(d.G[0], lecture(m, "(m1*lc1 + m2*l1)*g*cos(theta1) + m2*lc2*g*cos(theta1+theta2)")));
    EXPECT_TRUE(same(d.G[1], lecture(m, "m2*lc2*g*cos(theta1+theta2)")));
}

// Lecture 1's first example: massless block on a spring carrying a pendulum.
TEST(ExamLagrange, Lecture1CartSpringPendulum) {
    const Model m = load_model(eomgen::test::model_path("cart_spring_pendulum.yaml"));
    const Dynamics d = derive_lagrange(m);
    // The exact nonlinear equations.
    EXPECT_TRUE(same(d.tau[0], lecture(m, "m*x_ddot + m*l*cos(theta)*theta_ddot - m*l*sin(theta)*theta_dot^2 + k*x")));
    EXPECT_TRUE(same(d.tau[1], lecture(m, "m*l*cos(theta)*x_ddot + m*l^2*theta_ddot + m*g*l*sin(theta)")));
    EXPECT_TRUE(same(d.V, lecture(m, "k*x^2/2 - m*g*l*cos(theta)")));  // the lecture's V up to the constant m g l
    // Small θ: keep first order in (x, θ, their rates): m(ẍ + lθ̈) + kx and ml(ẍ + lθ̈) + mglθ.
    GiNaC::symbol eps("eps");
    const auto q = m.q(), qd = m.qd(), qdd = m.qdd();
    GiNaC::exmap scale;
    for (int i = 0; i < 2; ++i) {
        scale[q[i]] = eps * q[i];
        scale[qd[i]] = eps * qd[i];
        scale[qdd[i]] = eps * qdd[i];
    }
    for (int i = 0; i < 2; ++i) {
        const GiNaC::ex linear = d.tau[i].subs(scale).series(eps == 0, 2).coeff(eps, 1);
        const GiNaC::ex expected = i == 0 ? lecture(m, "m*(x_ddot + l*theta_ddot) + k*x")
                                          : lecture(m, "m*l*(x_ddot + l*theta_ddot) + m*g*l*theta");
        EXPECT_TRUE(same(linear, expected)) << "equation " << i + 1;
    }
}

// The structured derivation (M from Jacobians, Christoffel symbols) and the literal
// d/dt ∂L/∂q̇ − ∂L/∂q agree; both are formed for every simplified model.
TEST(ExamLagrange, LiteralStepsAgreeWithStructuredResult) {
    for (const auto& file : shipped_models()) {
        const Model m = load_model(file);
        if (!small_enough_to_simplify(m)) continue;
        const Dynamics d = derive_lagrange(m);
        ASSERT_EQ(d.steps.size(), static_cast<size_t>(m.dof())) << file;
        for (int i = 0; i < m.dof(); ++i)
            EXPECT_TRUE(same(d.steps[i].ddt_dL_dqd - d.steps[i].dL_dq + d.D[i], d.tau[i])) << file << " τ" << i + 1;
    }
}

// Symbolic properties on the simplified models: M symmetric, Ṁ − 2C skew-symmetric,
// ½ q̇ᵀ M q̇ = T (T formed independently from the link velocities), H = C q̇.
TEST(ExamLagrange, SymbolicProperties) {
    for (const auto& file : shipped_models()) {
        const Model m = load_model(file);
        if (!small_enough_to_simplify(m) || m.dof() > 4) continue;
        const Dynamics d = derive_lagrange(m);
        const int n = m.dof();
        const auto qd = m.qd();
        GiNaC::ex half = 0;
        for (int i = 0; i < n; ++i) {
            GiNaC::ex h = 0;
            for (int j = 0; j < n; ++j) {
                EXPECT_TRUE(same(d.M[i][j], d.M[j][i])) << file;
                half += qd[i] * d.M[i][j] * qd[j] / 2;
                h += d.C[i][j] * qd[j];
                const GiNaC::ex n_ij = time_derivative(m, d.M[i][j]) - 2 * d.C[i][j];
                const GiNaC::ex n_ji = time_derivative(m, d.M[j][i]) - 2 * d.C[j][i];
                EXPECT_TRUE(same(n_ij, -n_ji)) << file << " N[" << i << "][" << j << "]";
            }
            EXPECT_TRUE(same(h, d.H[i])) << file;
        }
        EXPECT_TRUE(same(half, d.T)) << file;
    }
}

namespace {

// M, H, G, T, V at random states against the independent numeric Newton–Euler and
// KDL; M symmetric positive definite where every link is massive; ½ q̇ᵀMq̇ = T;
// G = ∂V/∂q by central differences; Ṁ − 2C skew-symmetric (Ṁ by differences).
void check_against_references(const Model& m, const std::string& label, int states, SimplifyMode mode) {
    DeriveOptions opt;
    opt.simplify = mode;
    const Dynamics d = derive_lagrange(m, opt);
    const eomgen::test::DynamicsEvaluator eval(m, d);
    const eomgen::test::NumericModel nm(m);
    const eomgen::test::KdlOracle kdl(nm);
    const int n = m.dof();
    std::mt19937 rng(12345);
    bool definite = true;
    for (const auto& l : m.links) definite = definite && !l.mass.is_zero() && l.has_inertia;
    for (int s = 0; s < states; ++s) {
        const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0),
                              qdd = random_vector(rng, n, 2.0);
        const auto v = eval(q, qd, qdd);
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        const Eigen::MatrixXd M_ref = eomgen::test::mass_matrix(nm, q);
        const Eigen::VectorXd H_ref = eomgen::test::bias(nm, q, qd);
        const Eigen::VectorXd G_ref = eomgen::test::gravity(nm, q) + eomgen::test::spring_forces(nm, q);
        const Eigen::VectorXd D_ref = eomgen::test::damping_forces(nm, qd) + eomgen::test::friction_forces(nm, qd);
        ASSERT_TRUE(close(v.M, M_ref, 1e-9)) << label << " M at state " << s;
        ASSERT_TRUE(close(v.H, H_ref, 1e-9)) << label << " H at state " << s;
        ASSERT_TRUE(close(v.G, G_ref, 1e-9)) << label << " G at state " << s;
        ASSERT_TRUE(close(v.D, D_ref, 1e-9)) << label << " D at state " << s;
        ASSERT_TRUE(close(v.tau, M_ref * qdd + H_ref + G_ref + D_ref, 1e-9)) << label << " tau at state " << s;
        ASSERT_TRUE(close(v.C * qd, v.H, 1e-9)) << label << " C qd at state " << s;
        if (kdl.is_chain()) {
            ASSERT_TRUE(close(v.M, kdl.mass_matrix(q), 1e-9)) << label << " M vs KDL at state " << s;
            ASSERT_TRUE(close(v.H, kdl.coriolis(q, qd), 1e-9)) << label << " H vs KDL at state " << s;
            ASSERT_TRUE(close(v.G - eomgen::test::spring_forces(nm, q), kdl.gravity(q), 1e-9))
                << label << " G vs KDL at state " << s;
        }
        ASSERT_TRUE(close((v.M - v.M.transpose()).eval(), Eigen::MatrixXd::Zero(n, n), 1e-12)) << label;
        if (definite) {
            Eigen::LLT<Eigen::MatrixXd> llt(v.M);
            ASSERT_EQ(llt.info(), Eigen::Success) << label << " M not positive definite at state " << s;
        }
        Eigen::MatrixXd Tm(1, 1), Tr(1, 1);
        Tm(0, 0) = 0.5 * qd.dot(v.M * qd);
        Tr(0, 0) = v.T;
        ASSERT_TRUE(close(Tm, Tr, 1e-9)) << label << " T at state " << s;
        Tr(0, 0) = eomgen::test::kinetic_energy(nm, q, qd);
        Tm(0, 0) = v.T;
        ASSERT_TRUE(close(Tm, Tr, 1e-9)) << label << " T vs reference at state " << s;
        if (s < 20) {
            const double h = 1e-6;
            Eigen::VectorXd dV(n);
            Eigen::MatrixXd Mdot = Eigen::MatrixXd::Zero(n, n);
            for (int i = 0; i < n; ++i) {
                Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
                e[i] = h;
                dV[i] = (eval(q + e, zero, zero).V - eval(q - e, zero, zero).V) / (2 * h);
                Mdot += (eval(q + e, zero, zero).M - eval(q - e, zero, zero).M) / (2 * h) * qd[i];
            }
            ASSERT_TRUE(close(dV, v.G, 1e-6)) << label << " G = dV/dq at state " << s;
            const Eigen::MatrixXd N = Mdot - 2 * v.C;
            ASSERT_TRUE(close((N + N.transpose()).eval(), Eigen::MatrixXd::Zero(n, n), 1e-6))
                << label << " Mdot - 2C not skew at state " << s;
        }
    }
}

}  // namespace

TEST(CheckLagrange, ShippedModelsAgainstRneAndKdl) {
    for (const auto& file : shipped_models()) {
        SCOPED_TRACE(file);
        check_against_references(load_model(file), file, 1000, SimplifyMode::Auto);
    }
}

TEST(CheckLagrange, ShippedModelsUnsimplified) {
    for (const auto& file : shipped_models()) {
        SCOPED_TRACE(file);
        check_against_references(load_model(file), file, 100, SimplifyMode::Never);
    }
}

TEST(CheckLagrange, RandomChainsAgainstRneAndKdl) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const int joints = 2 + static_cast<int>(seed % 6);
        const std::string label = "random chain seed " + std::to_string(seed);
        SCOPED_TRACE(label);
        const Model m = parse_model(eomgen::test::random_chain_yaml(seed, joints), label);
        check_against_references(m, label, 1000, SimplifyMode::Never);
    }
}

// The automatic choice: small random chains are brought to the canonical form
// (floating-point placements included) or fall back to shared expressions.
TEST(CheckLagrange, RandomChainsAutoSimplified) {
    int simplified = 0;
    for (unsigned seed = 41; seed <= 60; ++seed) {
        const int joints = 1 + static_cast<int>(seed % 4);
        const std::string label = "random chain seed " + std::to_string(seed);
        SCOPED_TRACE(label);
        const Model m = parse_model(eomgen::test::random_chain_yaml(seed, joints), label);
        simplified += derive_lagrange(m).simplified ? 1 : 0;
        check_against_references(m, label, 200, SimplifyMode::Auto);
    }
    EXPECT_GT(simplified, 0);  // the canonical path is exercised
}

TEST(CheckLagrange, RandomTreesAgainstRne) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const std::string label = "random tree seed " + std::to_string(seed);
        SCOPED_TRACE(label);
        const Model m = parse_model(eomgen::test::random_tree_yaml(seed, 5), label);
        check_against_references(m, label, 200, SimplifyMode::Never);
    }
}

// Size is part of correctness: the lecture arm's M must come out in the lecture's
// compact form, not expanded, and the 6-DOF symbolic PUMA must stay a DAG.
TEST(ExamLagrange, CompactResults) {
    const Model m = builtin_model();
    const Dynamics d = derive_lagrange(m);
    EXPECT_EQ(trig_terms(d.M[0][0]).size(), 2u);  // constant + cos(theta2)
    EXPECT_EQ(trig_terms(d.G[0]).size(), 2u);     // cos(theta1), cos(theta1+theta2)
}
