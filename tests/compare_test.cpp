// The suite's numeric comparison helpers (support/compare.hpp) reject NaN and
// infinities: a result that is all NaN must fail every tolerance check, where
// Eigen's maxCoeff and std::max(worst, e) would silently drop the NaN.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "support/compare.hpp"

namespace {

using eomgen::test::close;
using eomgen::test::rel_err;
using eomgen::test::worst_of;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

VectorXd v2(double a, double b) { return (VectorXd(2) << a, b).finished(); }

TEST(Compare, CloseAcceptsWhatIsClose) {
    EXPECT_TRUE(close(v2(1, 1), v2(1, 1 + 1e-12), 1e-9));
    EXPECT_FALSE(close(v2(1, 1), v2(1, 1.1), 1e-9));
    EXPECT_FALSE(close(v2(1, 1), MatrixXd::Ones(2, 2), 1e-9)) << "shapes differ";
}

// A regression: [1, NaN] used to pass against [1, 1] (maxCoeff drops the NaN).
TEST(Compare, CloseRejectsNaNAndInfOnEitherSide) {
    for (const double bad : {kNaN, kInf, -kInf}) {
        SCOPED_TRACE(bad);
        EXPECT_FALSE(close(v2(1, bad), v2(1, 1), 1e-9));
        EXPECT_FALSE(close(v2(1, 1), v2(1, bad), 1e-9));
        EXPECT_FALSE(close(v2(bad, bad), v2(bad, bad), 1e-9));
        EXPECT_FALSE(close(v2(1, bad), v2(1, 1), kInf)) << "not even with an infinite tolerance";
    }
}

TEST(Compare, RelErrIsInfiniteForNaNAndInf) {
    EXPECT_DOUBLE_EQ(rel_err(v2(1, 2), v2(1, 2)), 0.0);
    EXPECT_NEAR(rel_err(v2(1, 2), v2(1, 2.5)), 0.5 / std::sqrt(1 + 6.25), 1e-15);
    EXPECT_EQ(rel_err(v2(1, 1), MatrixXd::Ones(2, 2)), kInf) << "shapes differ";
    for (const double bad : {kNaN, kInf, -kInf}) {
        SCOPED_TRACE(bad);
        EXPECT_EQ(rel_err(v2(1, bad), v2(1, 1)), kInf);
        EXPECT_EQ(rel_err(v2(1, 1), v2(1, bad)), kInf);
        EXPECT_EQ(rel_err(v2(bad, bad), v2(bad, bad)), kInf);
        EXPECT_EQ(rel_err(bad, 1.0), kInf);
        EXPECT_EQ(rel_err(1.0, bad), kInf);
        EXPECT_EQ(rel_err(bad, bad), kInf);
        EXPECT_FALSE(rel_err(bad, 1.0) < 1e-9);
        EXPECT_FALSE(rel_err(bad, 1.0) <= 1e-9);
    }
    EXPECT_DOUBLE_EQ(rel_err(3.0, 2.0), 0.5);
    EXPECT_DOUBLE_EQ(rel_err(0.5, 0.25), 0.25);  // scale max(1, |ref|)
}

// A regression: `worst = std::max(worst, e)` stays 0 when every e is NaN.
TEST(Compare, WorstOfKeepsNaN) {
    double plain = 0, safe = 0;
    for (int k = 0; k < 3; ++k) {
        plain = std::max(plain, kNaN);
        safe = worst_of(safe, kNaN);
    }
    EXPECT_EQ(plain, 0.0) << "the pattern this replaces";
    EXPECT_EQ(safe, kInf);
    EXPECT_EQ(worst_of(kNaN, 0.0), kInf);
    EXPECT_EQ(worst_of(0.1, kInf), kInf);
    EXPECT_DOUBLE_EQ(worst_of(0.1, 0.2), 0.2);
    EXPECT_DOUBLE_EQ(worst_of(0.3, 0.2), 0.3);
    // The accumulated worst error of all-NaN results fails the check that uses it.
    double worst = 0;
    for (const double a : {kNaN, kNaN}) worst = worst_of(worst, rel_err(a, 1.0));
    EXPECT_NONFATAL_FAILURE(EXPECT_LE(worst, 1e-9), "worst");
}

// The assertions built on the helpers fail (not pass) on NaN results.
TEST(Compare, AssertionsOnNaNFail) {
    const VectorXd nan = v2(kNaN, kNaN), one = v2(1, 1);
    EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(close(nan, one, 1e-9)), "not finite");
    EXPECT_NONFATAL_FAILURE(EXPECT_LT(rel_err(nan, one), 1e-9), "rel_err");
    EXPECT_NONFATAL_FAILURE(EXPECT_LT(rel_err(one, nan), 1e-9), "rel_err");
}

}  // namespace
