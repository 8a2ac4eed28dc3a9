// Small oscillations (eomgen derive --linearize): lecture 1's cart–spring–pendulum
// gives ω² = g / (l + m g / k) and one infinite frequency (the massless block makes
// M0 singular); the planar 2R arm hanging down agrees with an independent numeric
// eigen-solve (mass matrix and gravity from the numeric Newton–Euler of
// tests/support, K by central differences); a non-equilibrium point is rejected.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "dynamics/lagrange.hpp"
#include "dynamics/linearize.hpp"
#include "simplification/trig_canonical.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

using namespace eomgen;

namespace {

GiNaC::ex param(const Model& m, const std::string& name) { return m.find_parameter(name)->symbol; }

}  // namespace

TEST(Linearize, ExamCartSpringPendulumLectureFrequency) {
    const Model model = load_model(test::model_path("cart_spring_pendulum.yaml"));
    const Dynamics d = derive_lagrange(model);
    const Linearization lin = linearize(model, d, parse_operating_point(model, ""));
    ASSERT_TRUE(lin.symbolic);
    ASSERT_EQ(lin.omega2.size(), 1u);
    EXPECT_EQ(lin.infinite, 1);
    const GiNaC::ex g = param(model, "g"), l = param(model, "l"), m = param(model, "m"), k = param(model, "k");
    EXPECT_TRUE(GiNaC::normal(lin.omega2[0] - g / (l + m * g / k)).is_zero()) << lin.omega2[0];
    ASSERT_EQ(lin.omega2_numeric.size(), 2u);
    EXPECT_NEAR(lin.omega2_numeric[0], 9.81 / (1 + 9.81 / 10), 1e-9);
    EXPECT_TRUE(std::isinf(lin.omega2_numeric[1]));
}

TEST(Linearize, CheckTwoLinkHangingDownAgreesWithNumericEigenSolve) {
    const Model model = load_model(test::model_path("two_link_planar.yaml"));
    const Dynamics d = derive_lagrange(model);
    const Linearization lin = linearize(model, d, parse_operating_point(model, "theta1=-pi/2"));
    EXPECT_EQ(lin.infinite, 0);
    ASSERT_EQ(lin.omega2_numeric.size(), 2u);

    const test::NumericModel nm(model);
    Eigen::VectorXd q0(2);
    q0 << -M_PI / 2, 0;
    const Eigen::MatrixXd M0 = test::mass_matrix(nm, q0);
    const double h = 1e-6;
    Eigen::MatrixXd K(2, 2);
    for (int j = 0; j < 2; ++j) {
        Eigen::VectorXd dq = Eigen::VectorXd::Zero(2);
        dq(j) = h;
        K.col(j) = (test::gravity(nm, q0 + dq) - test::gravity(nm, q0 - dq)) / (2 * h);
    }
    ASSERT_LT(test::gravity(nm, q0).norm(), 1e-12);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K + K.transpose()), M0);
    Eigen::VectorXd reference = es.eigenvalues();
    std::sort(reference.data(), reference.data() + reference.size());
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(lin.omega2_numeric[i], reference(i), 1e-6 * reference(i));

    // The exact roots (a quadratic in ω²) agree at the defaults too.
    ASSERT_TRUE(lin.symbolic);
    ASSERT_EQ(lin.omega2.size(), 2u);
    std::vector<double> exact;
    for (const auto& w2 : lin.omega2)
        exact.push_back(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(w2.subs(model.default_values()))).to_double());
    std::sort(exact.begin(), exact.end());
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(exact[i], reference(i), 1e-6 * reference(i));
}

TEST(Linearize, GeneralizedFrequenciesHandleSingularMassMatrix) {
    // K = diag(2, 3), M0 = diag(1, 0): ω² = 2 and ∞.
    const auto w2 = generalized_frequencies_squared({{2, 0}, {0, 3}}, {{1, 0}, {0, 0}});
    ASSERT_EQ(w2.size(), 2u);
    EXPECT_NEAR(w2[0], 2, 1e-12);
    EXPECT_TRUE(std::isinf(w2[1]));
    // A singular K (a free coordinate): ω² = 0 and 4.
    const auto free = generalized_frequencies_squared({{0, 0}, {0, 4}}, {{1, 0}, {0, 1}});
    EXPECT_NEAR(free[0], 0, 1e-12);
    EXPECT_NEAR(free[1], 4, 1e-12);
}

TEST(Linearize, NonEquilibriumIsRejectedWithExitTwo) {
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                     "' --linearize");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("not an equilibrium"), std::string::npos) << r.output;
    // The message names G(q0) in structural order: the same text on every run (GiNaC's
    // printer orders the terms by hash, which varies with the addresses).
    for (int run = 0; run < 3; ++run) {
        const auto again = test::run_command(test::eomgen_binary() + " derive '" +
                                             test::model_path("three_link_planar.yaml") + "' --linearize");
        EXPECT_EQ(again.status, 2) << again.output;
        static std::string first;
        if (run == 0) first = again.output;
        EXPECT_EQ(again.output, first);
    }
    const auto ok = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                      "' --linearize --at theta1=-pi/2");
    EXPECT_EQ(ok.status, 0) << ok.output;
    EXPECT_NE(ok.output.find("omega^2 = "), std::string::npos) << ok.output;
    const auto bad = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                       "' --linearize --at phi=1");
    EXPECT_EQ(bad.status, 2) << bad.output;
}

namespace {

// A point mass on a radial spring (stiffness k, rest length r0) swinging in the
// vertical plane: the elastic pendulum. Hanging at rest, r = r0 + m g / k, and the
// two modes are the pendulum's g / r and the spring's k / m.
const char* const kElasticPendulum = R"(name: elastic_pendulum
gravity: [0, -g, 0]
parameters:
  m: {value: 1.5}
  k: {value: 40}
  r0: {value: 0.8}
  g: {value: 9.81}
links:
  - name: arm
    joint: {name: theta, type: revolute, axis: [0, 0, 1]}
    mass: 0
  - name: bob
    joint: {name: r, type: prismatic, axis: [0, -1, 0], spring: {stiffness: k, rest: r0}}
    mass: m
)";

bool has_square_root(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
        !GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer())
        return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_square_root(e.op(i))) return true;
    return false;
}

std::string write_model(const std::string& name, const std::string& text) {
    static const std::string dir = test::make_temp_dir("eomgen-linearize-test");
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST(Linearize, ExamElasticPendulumRootsReadAsTheTextbookGivesThem) {
    const Model model = parse_model(kElasticPendulum, "elastic_pendulum.yaml");
    const Dynamics d = derive_lagrange(model);
    const Linearization lin = linearize(model, d, parse_operating_point(model, "r=r0+m*g/k"));
    ASSERT_TRUE(lin.symbolic);
    ASSERT_EQ(lin.omega2.size(), 2u);
    const GiNaC::ex g = param(model, "g"), r0 = param(model, "r0"), m = param(model, "m"), k = param(model, "k");
    const GiNaC::ex pendulum = g / (r0 + m * g / k), spring = k / m;
    // Both roots, without the square root of the discriminant (a perfect square).
    const bool in_order = GiNaC::normal(lin.omega2[0] - pendulum).is_zero();
    EXPECT_TRUE(GiNaC::normal(lin.omega2[in_order ? 0 : 1] - pendulum).is_zero()) << lin.omega2[0];
    EXPECT_TRUE(GiNaC::normal(lin.omega2[in_order ? 1 : 0] - spring).is_zero()) << lin.omega2[1];
    for (const auto& w2 : lin.omega2) EXPECT_FALSE(has_square_root(w2)) << w2;
    // The determinant itself, (m g r_e - m r_e^2 w2)(k - m w2), not a multiple of it.
    const GiNaC::ex re = r0 + m * g / k;
    const GiNaC::ex det = (m * g * re - lin.lambda * m * re * re) * (k - lin.lambda * m);
    EXPECT_TRUE(GiNaC::normal(lin.characteristic - det).is_zero()) << lin.characteristic;

    // The summary prints them so, and the same text on every run.
    const std::string path = write_model("elastic_pendulum.yaml", kElasticPendulum);
    const std::string command = test::eomgen_binary() + " derive '" + path + "' --linearize --at 'r=r0+m*g/k'";
    const auto r = test::run_command(command);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("sqrt"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("omega^2 = k/m\n"), std::string::npos) << r.output;
    for (int run = 0; run < 2; ++run) EXPECT_EQ(test::run_command(command).output, r.output);
}

// The same equilibrium given in numbers (r = 0.8 + 1.5 * 9.81 / 40): G(q0) vanishes at
// the parameters' defaults, not for every g. Linearized there, in numbers, with the same
// frequencies; a point that is no equilibrium even there is still rejected.
TEST(Linearize, AnEquilibriumAtTheDefaultsOnlyIsLinearizedThere) {
    const Model model = parse_model(kElasticPendulum, "elastic_pendulum.yaml");
    const Dynamics d = derive_lagrange(model);
    const Linearization lin = linearize(model, d, parse_operating_point(model, "r=1.167875"));
    EXPECT_FALSE(lin.exact);
    ASSERT_EQ(lin.omega2_numeric.size(), 2u);
    const double pendulum = 9.81 / 1.167875, spring = 40 / 1.5;
    EXPECT_NEAR(lin.omega2_numeric[0], std::min(pendulum, spring), 1e-9 * spring);
    EXPECT_NEAR(lin.omega2_numeric[1], std::max(pendulum, spring), 1e-9 * spring);
    EXPECT_THROW(linearize(model, d, parse_operating_point(model, "r=1.2")), ModelError);

    const std::string path = write_model("elastic_pendulum_numbers.yaml", kElasticPendulum);
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path + "' --linearize --at r=1.167875");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("at the parameters' defaults"), std::string::npos) << r.output;
}

TEST(Linearize, AFreeCoordinateHasAZeroFrequencyNotAMinusZero) {
    // A pendulum on a cart without a spring: x is free, K has a zero row.
    const std::string path = write_model("free_cart.yaml", R"(name: free_cart
gravity: [0, -g, 0]
parameters:
  m: {value: 1.0}
  mc: {value: 2.0}
  l: {value: 0.7}
  g: {value: 9.81}
links:
  - name: cart
    joint: {name: x, type: prismatic, axis: [1, 0, 0]}
    mass: mc
  - name: pendulum
    joint: {name: theta, type: revolute, axis: [0, 0, 1]}
    mass: m
    com: [0, -l, 0]
)");
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path + "' --linearize");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("omega^2 = -0"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("unstable"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("omega^2 = 0"), std::string::npos) << r.output;
}

TEST(Linearize, AtWithoutLinearizeIsAnError) {
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                     "' --at theta1=-pi/2");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--linearize"), std::string::npos) << r.output;
}

// --- Damping, mode shapes and the state-space form ---------------------------

namespace {

double value(const GiNaC::ex& e, const Model& model) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(model.default_values()))).to_double();
}

// A point mass m hanging on a massless rod of length l: ω² = g / l.
const char* const kPendulum = R"(name: simple_pendulum
gravity: [0, -g, 0]
parameters: {m: 0.7, l: 0.45, g: 9.81}
links:
  - name: rod
    joint: {name: theta, type: revolute, axis: [0, 0, 1]}
    mass: m
    com: [0, -l, 0]
)";

// A mass m on a spring k with a dashpot b: ζ = b / (2 √(k m)).
const char* const kSpringMass = R"(name: spring_mass
gravity: [0, 0, -g]
parameters: {m: 2.0, k: 50.0, b: 1.5, g: 9.81}
links:
  - name: block
    joint: {name: x, type: prismatic, axis: [1, 0, 0], spring: {stiffness: k, rest: 0}, damping: b}
    mass: m
)";

// A double pendulum damped at its first joint only: D0 = diag(b, 0) is not
// proportional to M0 and K.
const char* const kDampedDoublePendulum = R"(name: damped_double_pendulum
gravity: [0, -g, 0]
parameters: {m1: 1.3, m2: 0.8, l1: 0.6, l2: 0.4, b: 0.9, g: 9.81}
links:
  - name: upper
    joint: {name: phi1, type: revolute, axis: [0, 0, 1], damping: b}
    mass: m1
    com: [0, -l1, 0]
  - name: lower
    joint: {name: phi2, type: revolute, axis: [0, 0, 1], friction: {viscous: b/3}}
    origin: {xyz: [0, -l1, 0]}
    mass: m2
    com: [0, -l2, 0]
)";

}  // namespace

TEST(Linearize, ExamSimplePendulumOmegaSquaredIsGOverL) {
    const Model model = parse_model(kPendulum, "simple_pendulum.yaml");
    const Linearization lin = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    ASSERT_EQ(lin.omega2.size(), 1u);
    EXPECT_TRUE(GiNaC::normal(lin.omega2[0] - param(model, "g") / param(model, "l")).is_zero()) << lin.omega2[0];
    // Undamped: D0 = 0, A = [[0, 1], [-g/l, 0]], B = [[0], [1/(m l^2)]].
    EXPECT_TRUE(lin.D0[0][0].is_zero());
    ASSERT_EQ(lin.A.size(), 2u);
    EXPECT_TRUE(GiNaC::normal(lin.A[1][0] + param(model, "g") / param(model, "l")).is_zero()) << lin.A[1][0];
    EXPECT_TRUE(lin.A[1][1].is_zero());
    const GiNaC::ex ml2 = param(model, "m") * GiNaC::pow(param(model, "l"), 2);
    EXPECT_TRUE(GiNaC::normal(lin.B[1][0] - 1 / ml2).is_zero()) << lin.B[1][0];
}

TEST(Linearize, ExamDampedSpringMassZetaIsBOverTwoRootKM) {
    const Model model = parse_model(kSpringMass, "spring_mass.yaml");
    const Linearization lin = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    const GiNaC::ex m = param(model, "m"), k = param(model, "k"), b = param(model, "b");
    EXPECT_TRUE((lin.D0[0][0] - b).is_zero()) << lin.D0[0][0];
    ASSERT_EQ(lin.exact_modes.size(), 1u);
    const GiNaC::ex expected = b / (2 * GiNaC::sqrt(k * m));
    // Equal as functions of positive parameters: compare the squares exactly and the values.
    EXPECT_TRUE(GiNaC::normal(GiNaC::pow(lin.exact_modes[0].zeta, 2) - GiNaC::pow(expected, 2)).is_zero())
        << lin.exact_modes[0].zeta;
    EXPECT_NEAR(value(lin.exact_modes[0].zeta, model), 1.5 / (2 * std::sqrt(50.0 * 2.0)), 1e-12);
    ASSERT_EQ(lin.modes.size(), 1u);
    EXPECT_TRUE(lin.proportional);
    EXPECT_NEAR(lin.modes[0].zeta, 1.5 / (2 * std::sqrt(100.0)), 1e-12);
    // A's eigenvalues are -ζω_n ± iω_n√(1-ζ²), and their damping ratio is ζ.
    ASSERT_EQ(lin.eigenvalues.size(), 2u);
    const double wn = std::sqrt(25.0), zeta = 0.075;
    EXPECT_NEAR(lin.eigenvalues[1].real(), -zeta * wn, 1e-10);
    EXPECT_NEAR(lin.eigenvalues[1].imag(), wn * std::sqrt(1 - zeta * zeta), 1e-10);
    EXPECT_NEAR(damping_ratio(lin.eigenvalues[1]), zeta, 1e-12);
    // The summary says so.
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + write_model("spring_mass.yaml", kSpringMass) +
                                     "' --linearize");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("zeta = 0.075"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("D0_11 = b"), std::string::npos) << r.output;
}

TEST(Linearize, ExamCartPoleAMatrixAsInTheTextbook) {
    // Åström & Murray (Feedback Systems, example 2.1 / Ogata), a point mass m at the
    // tip of a pole of length l on a cart of mass M, upright: with θ counter-clockwise
    // (the bob at x − l sin θ; the textbooks' θ with the opposite sign, which flips the
    // signs of the couplings between x and θ),
    //   A = [0 0 1 0; 0 0 0 1; 0 m g/M 0 0; 0 (M+m) g/(M l) 0 0],  B(:, 1) = [0 0 1/M 1/(M l)].
    const Model model = load_model(test::model_path("cart_pole.yaml"));
    const Linearization lin = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    const GiNaC::ex M = param(model, "mc"), m = param(model, "m"), l = param(model, "l"), g = param(model, "g");
    const ExMatrix A = {{0, 0, 1, 0}, {0, 0, 0, 1}, {0, m * g / M, 0, 0}, {0, (M + m) * g / (M * l), 0, 0}};
    const ExVector B1 = {0, 0, 1 / M, 1 / (M * l)};
    ASSERT_EQ(lin.A.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) EXPECT_TRUE(GiNaC::normal(lin.A[i][j] - A[i][j]).is_zero()) << i << j << lin.A[i][j];
        EXPECT_TRUE(GiNaC::normal(lin.B[i][0] - B1[i]).is_zero()) << i << lin.B[i][0];
    }
    // Upright is unstable: one ω² < 0, one free coordinate (ω² = 0).
    ASSERT_EQ(lin.omega2_numeric.size(), 2u);
    EXPECT_NEAR(lin.omega2_numeric[0], -(1.2 * 9.81) / (1.0 * 0.5), 1e-9);
    EXPECT_EQ(lin.omega2_numeric[1], 0.0);
}

TEST(Linearize, UndampedAEigenvaluesArePlusMinusIOmega) {
    const Model model = load_model(test::model_path("two_link_planar.yaml"));
    const Linearization lin = linearize(model, derive_lagrange(model), parse_operating_point(model, "theta1=-pi/2"));
    ASSERT_EQ(lin.eigenvalues.size(), 4u);
    ASSERT_EQ(lin.modes.size(), 2u);
    // Sorted by imaginary part: -iω2, -iω1, iω1, iω2.
    const double w1 = std::sqrt(lin.omega2_numeric[0]), w2 = std::sqrt(lin.omega2_numeric[1]);
    const double expected[4] = {-w2, -w1, w1, w2};
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(lin.eigenvalues[k].real(), 0, 1e-9);
        EXPECT_NEAR(lin.eigenvalues[k].imag(), expected[k], 1e-9 * w2);
    }
    // Each mode shape solves (K − ω² M0) v = 0 and has its largest component 1.
    for (const auto& mode : lin.modes) {
        Eigen::Vector2d v(mode.shape[0], mode.shape[1]);
        Eigen::Matrix2d K, M;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) {
                K(i, j) = lin.K_numeric[i][j];
                M(i, j) = lin.M0_numeric[i][j];
            }
        EXPECT_LT(((K - mode.omega2 * M) * v).norm(), 1e-9 * K.norm());
        EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    }
}

TEST(Linearize, CheckNumericAMatchesCentralDifferencesOfForwardDynamics) {
    const Model model = parse_model(kDampedDoublePendulum, "damped_double_pendulum.yaml");
    const Linearization lin = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    ASSERT_EQ(lin.A_numeric.size(), 4u);
    EXPECT_FALSE(lin.proportional);  // damping at one joint only
    for (const auto& mode : lin.modes) EXPECT_TRUE(std::isnan(mode.zeta));
    const test::NumericModel nm(model);
    const int n = 2;
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n), zero = Eigen::VectorXd::Zero(n);
    const double h = 1e-6;
    for (int j = 0; j < 2 * n; ++j) {
        Eigen::VectorXd dq = Eigen::VectorXd::Zero(n), dqd = Eigen::VectorXd::Zero(n);
        (j < n ? dq : dqd)(j % n) = h;
        const Eigen::VectorXd col =
            (test::forward_dynamics(nm, q0 + dq, dqd, zero) - test::forward_dynamics(nm, q0 - dq, -dqd, zero)) / (2 * h);
        for (int i = 0; i < n; ++i) {
            EXPECT_NEAR(lin.A_numeric[n + i][j], col(i), 1e-6 * (1 + std::abs(col(i)))) << i << "," << j;
            EXPECT_NEAR(lin.A_numeric[i][j], i + n == j ? 1.0 : 0.0, 0);
        }
    }
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd dtau = Eigen::VectorXd::Zero(n);
        dtau(j) = h;
        const Eigen::VectorXd col =
            (test::forward_dynamics(nm, q0, zero, dtau) - test::forward_dynamics(nm, q0, zero, -dtau)) / (2 * h);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(lin.B_numeric[n + i][j], col(i), 1e-6 * (1 + std::abs(col(i))));
    }
    // The exact A agrees with the numeric one at the defaults.
    for (int i = 0; i < 2 * n; ++i)
        for (int j = 0; j < 2 * n; ++j) EXPECT_NEAR(value(lin.A[i][j], model), lin.A_numeric[i][j], 1e-12);
}

TEST(Linearize, JsonHasTheLinearizationObject) {
    const std::string path = write_model("damped_double_pendulum.yaml", kDampedDoublePendulum);
    const std::string dir = test::make_temp_dir("eomgen-linearize-json");
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + path + "' --linearize --json '" + dir +
                                     "/out.json' --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(dir + "/out.json");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto j = nlohmann::json::parse(text);
    ASSERT_TRUE(j.contains("linearization"));
    const auto& lin = j["linearization"];
    for (const char* key : {"at", "M0", "K", "D0", "omega2", "modes", "A", "B"}) EXPECT_TRUE(lin.contains(key)) << key;
    EXPECT_EQ(lin["at"]["phi1"], "0");
    EXPECT_EQ(lin["D0"][0][0], "b");
    EXPECT_EQ(lin["D0"][1][1], "b/3");
    EXPECT_EQ(lin["A"].size(), 4u);
    EXPECT_EQ(lin["B"][2].size(), 2u);
    EXPECT_EQ(lin["modes"].size(), 2u);
    EXPECT_EQ(lin["modes"][0]["shape"].size(), 2u);
    EXPECT_TRUE(lin["modes"][0]["zeta"].is_null());  // not proportional
    EXPECT_EQ(lin["proportional_damping"], false);
    // The numbers agree with the library's.
    const Model model = parse_model(kDampedDoublePendulum, "damped_double_pendulum.yaml");
    const Linearization l = linearize(model, derive_lagrange(model), parse_operating_point(model, ""));
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(lin["values"]["A"][i][k].get<double>(), l.A_numeric[i][k]);
    EXPECT_EQ(lin["values"]["eigenvalues"].size(), 4u);
}
