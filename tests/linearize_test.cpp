// Small oscillations (eomgen derive --linearize): lecture 1's cart–spring–pendulum
// gives ω² = g / (l + m g / k) and one infinite frequency (the massless block makes
// M0 singular); the planar 2R arm hanging down agrees with an independent numeric
// eigen-solve (mass matrix and gravity from the numeric Newton–Euler of
// tests/support, K by central differences); a non-equilibrium point is rejected.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>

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

TEST(Linearize, exam_CartSpringPendulumLectureFrequency) {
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

TEST(Linearize, check_TwoLinkHangingDownAgreesWithNumericEigenSolve) {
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

TEST(Linearize, exam_ElasticPendulumRootsReadAsTheTextbookGivesThem) {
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
