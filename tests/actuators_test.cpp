// Actuators and friction (joint keys `rotor` and `friction`, equations.hpp): the
// reflected rotor inertia r² J_m in M and the friction terms in D, in both
// derivations, the Newton–Euler τ program and the composite-rigid-body M, against
// the independent numeric references (support/numeric_rne: the rotor as a body
// spinning at r q̇, friction evaluated in double).
#include <gtest/gtest.h>

#include <random>

#include "dynamics/composite_rigid_body.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "simplification/cse.hpp"
#include "simplification/evaluator.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/test_paths.hpp"

namespace {

using namespace eomgen;
using Eigen::VectorXd;

const char* kGeared = R"(name: geared_arm
parameters:
  m1: 2.0
  m2: 1.0
  L1: 0.5
  Jm: 3.0e-5
  r: 100
  b: 0.2
  fc: 1.5
links:
  - name: link1
    joint: {name: q1, axis: [0, 1, 0], rotor: {inertia: Jm, gear_ratio: r}, friction: {viscous: b, coulomb: fc}}
    mass: m1
    com: [L1/2, 0, 0]
    inertia: {ixx: 0.001, iyy: m1*L1^2/12, izz: m1*L1^2/12}
  - name: link2
    joint: {name: q2, axis: [0, 1, 0], rotor: {inertia: 2*Jm, gear_ratio: -50}, damping: 0.05,
            friction: {viscous: 0.1, coulomb: 0.8, model: sign}}
    origin: {xyz: [L1, 0, 0]}
    mass: m2
    com: [0.2, 0.01, 0]
    inertia: {ixx: 0.0005, iyy: 0.01, izz: 0.0102, ixy: 0.0002}
  - name: slider
    joint: {name: s3, type: prismatic, axis: [1, 0, 0], friction: {coulomb: 2, smoothing: 0.05}}
    origin: {xyz: [0.4, 0, 0]}
    mass: 0.5
)";

TEST(Actuators, BothDerivationsMatchTheNumericReference) {
    const Model m = parse_model(kGeared, "geared_arm.yaml");
    const Dynamics lag = derive_lagrange(m), ne = derive_newton_euler(m);
    const test::NumericModel nm(m);
    EXPECT_DOUBLE_EQ(nm.links[0].rotor_inertia * nm.links[0].gear_ratio * nm.links[0].gear_ratio, 0.3);
    const test::DynamicsEvaluator el(m, lag), en(m, ne);
    std::mt19937 rng(23);
    for (int k = 0; k < 200; ++k) {
        const VectorXd q = test::random_vector(rng, 3, 1.5), qd = test::random_vector(rng, 3, 0.2),
                       qdd = test::random_vector(rng, 3, 3);
        const VectorXd ref = test::inverse_dynamics_full(nm, q, qd, qdd);
        const auto l = el(q, qd, qdd), n = en(q, qd, qdd);
        ASSERT_TRUE(test::close(l.tau, ref, 1e-9)) << "Lagrange, state " << k;
        ASSERT_TRUE(test::close(n.tau, ref, 1e-9)) << "Newton-Euler, state " << k;
        ASSERT_TRUE(test::close(l.M, test::mass_matrix(nm, q), 1e-9));
        ASSERT_TRUE(test::close(n.M, l.M, 1e-9));
        ASSERT_TRUE(test::close(l.D, test::damping_forces(nm, qd) + test::friction_forces(nm, qd), 1e-9));
        ASSERT_NEAR(l.T, test::kinetic_energy(nm, q, qd), 1e-9);
    }
}

TEST(Actuators, TauProgramAndCompositeRigidBodyIncludeRotorsAndFriction) {
    const Model m = parse_model(kGeared, "geared_arm.yaml");
    const test::NumericModel nm(m);
    const Program tau = newton_euler_tau_program(m);
    const Program crb = composite_rigid_body_mass_matrix(m);
    std::vector<GiNaC::symbol> inputs;
    for (const auto& s : m.q()) inputs.push_back(s);
    for (const auto& s : m.qd()) inputs.push_back(s);
    for (const auto& s : m.qdd()) inputs.push_back(s);
    const Evaluator et(inline_program(tau), inputs, m.default_values());
    const Evaluator ec(inline_program(crb), inputs, m.default_values());
    std::mt19937 rng(29);
    for (int k = 0; k < 100; ++k) {
        const VectorXd q = test::random_vector(rng, 3, 1.5), qd = test::random_vector(rng, 3, 0.2),
                       qdd = test::random_vector(rng, 3, 3);
        std::vector<double> x(q.data(), q.data() + 3);
        x.insert(x.end(), qd.data(), qd.data() + 3);
        x.insert(x.end(), qdd.data(), qdd.data() + 3);
        const std::vector<double> t = et(x), c = ec(x);
        const VectorXd ref = test::inverse_dynamics_full(nm, q, qd, qdd);
        for (int i = 0; i < 3; ++i) ASSERT_NEAR(t[i], ref[i], 1e-9 * std::max(1.0, std::abs(ref[i])));
        const Eigen::MatrixXd M = test::mass_matrix(nm, q);
        size_t e = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j <= i; ++j, ++e) ASSERT_NEAR(c[e], M(i, j), 1e-9);
    }
}

TEST(Actuators, ExactFormsAndTheCoulombModels) {
    const Model m = parse_model(kGeared, "geared_arm.yaml");
    const Dynamics d = derive_lagrange(m, DeriveOptions{SimplifyMode::Always});
    const GiNaC::symtab s = m.symbols();
    // r² J_m appears literally on the diagonal, nowhere else.
    EXPECT_TRUE(d.M[0][0].has(GiNaC::ex_to<GiNaC::symbol>(s.at("Jm"))));
    EXPECT_FALSE(d.M[1][0].has(GiNaC::ex_to<GiNaC::symbol>(s.at("Jm"))));
    const GiNaC::ex q1d = s.at("q1_dot"), q2d = s.at("q2_dot"), s3d = s.at("s3_dot");
    const GiNaC::ex b = s.at("b"), fc = s.at("fc");
    EXPECT_TRUE((d.D[0] - (b * q1d + fc * GiNaC::tanh(1000 * q1d))).expand().is_zero()) << d.D[0];
    EXPECT_TRUE((d.D[1] - (GiNaC::numeric(3, 20) * q2d + GiNaC::numeric(4, 5) * GiNaC::csgn(q2d))).expand().is_zero())
        << d.D[1];
    EXPECT_TRUE((d.D[2] - 2 * GiNaC::tanh(20 * s3d)).expand().is_zero()) << d.D[2];
    EXPECT_NE(coulomb_friction_statement(m).find("smooth"), std::string::npos);
    EXPECT_NE(coulomb_friction_statement(m).find("sign"), std::string::npos);
}

}  // namespace
