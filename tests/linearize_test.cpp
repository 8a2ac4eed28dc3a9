// Small oscillations (eomgen derive --linearize): lecture 1's cart–spring–pendulum
// gives ω² = g / (l + m g / k) and one infinite frequency (the massless block makes
// M0 singular); the planar 2R arm hanging down agrees with an independent numeric
// eigen-solve (mass matrix and gravity from the numeric Newton–Euler of
// tests/support, K by central differences); a non-equilibrium point is rejected.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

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
