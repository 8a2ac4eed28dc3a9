// detail::sincos and detail::sincos_pair of the generated header
// (templates/cpp_header.hpp.in): every function of the header computes its joints'
// sines and cosines with them. For double they reduce the angle by pi/2 in three
// parts, sum the minimax polynomial of the sine and take the cosine's square root; checked
// here against the long-double sinl and cosl (glibc: correctly rounded to far more
// than double's 53 bits), and, outside its range and for the other scalar types,
// for being exactly the type's own sin and cos.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <limits>
#include <random>
#include "support/compare.hpp"

#include "runtime.hpp"  // the generated header of the two-link planar arm (any model has the same detail::sincos)

namespace {

namespace gen = eom::check_runtime::detail;

// |v - exact| in units in the last place of the exact value rounded to double.
double ulps(double v, long double exact) {
    const double r = static_cast<double>(exact);
    const double ulp = std::nextafter(std::fabs(r), std::numeric_limits<double>::infinity()) - std::fabs(r);
    return static_cast<double>(std::fabs(static_cast<long double>(v) - exact)) / ulp;
}

TEST(CppHeaderSincos, WithinThreeUlpOverTheReducedRange) {
    std::mt19937_64 random(20261216);
    std::uniform_real_distribution<double> exponent(-20, 5), unit(0, 1);
    double worst = 0, worst_x = 0;
    for (int i = 0; i < 400000; ++i) {
        // |x| from 1e-20 to 1e5, log-uniform, either sign; the bound itself included.
        double x = std::pow(10.0, exponent(random)) * (unit(random) < 0.5 ? -1 : 1);
        if (i == 0) x = 1.0e5;
        if (i == 1) x = -1.0e5;
        double s = 0, c = 0;
        gen::sincos<double>(x, s, c);
        for (double e : {ulps(s, sinl(static_cast<long double>(x))), ulps(c, cosl(static_cast<long double>(x)))})
            if (e > worst) worst = e, worst_x = x;
    }
    EXPECT_LE(worst, 3.0) << "at x = " << worst_x;
}

TEST(CppHeaderSincos, ExactAtTheQuadrantsAndSmallNearTheirZeros) {
    // Near k pi/2, where the reduction leaves a tiny remainder: the result near 0 must
    // be small in absolute terms (the remainder's own error), the other near ±1.
    for (long k = -70000; k <= 70000; k += 7) {
        const double x = static_cast<double>(k) * 1.5707963267948966;
        double s = 0, c = 0;
        gen::sincos<double>(x, s, c);
        const long double sl = sinl(static_cast<long double>(x)), cl = cosl(static_cast<long double>(x));
        ASSERT_LE(static_cast<double>(std::fabs(s - sl)), 4e-16) << "x = " << x;
        ASSERT_LE(static_cast<double>(std::fabs(c - cl)), 4e-16) << "x = " << x;
        ASSERT_NEAR(s * s + c * c, 1.0, 5e-16) << "x = " << x;
    }
    double s = 1, c = 0;
    gen::sincos<double>(0.0, s, c);
    EXPECT_EQ(s, 0.0);
    EXPECT_EQ(c, 1.0);
}

TEST(CppHeaderSincos, OutsideTheRangeAndForOtherScalarsTheTypesOwnFunctions) {
    for (double x : {1.0000001e5, -3.0e7, 1e300, -1e300}) {
        double s = 0, c = 0;
        gen::sincos<double>(x, s, c);
        EXPECT_EQ(s, std::sin(x)) << x;
        EXPECT_EQ(c, std::cos(x)) << x;
    }
    for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
        double s = 0, c = 0;
        gen::sincos<double>(x, s, c);
        EXPECT_TRUE(std::isnan(s)) << x;
        EXPECT_TRUE(std::isnan(c)) << x;
    }
    for (float x : {0.3f, -2.5f, 1234.5f}) {
        float s = 0, c = 0;
        gen::sincos<float>(x, s, c);
        EXPECT_EQ(s, std::sin(x));
        EXPECT_EQ(c, std::cos(x));
    }
    using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
    const AD x(0.7, 2, 0);  // value 0.7, derivative e_0
    AD s, c;
    gen::sincos<AD>(x, s, c);
    EXPECT_EQ(s.value(), std::sin(0.7));
    EXPECT_EQ(c.value(), std::cos(0.7));
    EXPECT_DOUBLE_EQ(s.derivatives()[0], std::cos(0.7));
    EXPECT_DOUBLE_EQ(c.derivatives()[0], -std::sin(0.7));
    EXPECT_EQ(s.derivatives()[1], 0.0);
}

// detail::sincos_pair: both lanes within 3 ulp, each the same as detail::sincos of its
// own angle (the same operations, lane by lane; where the compiler may fuse multiplies
// and adds, within an ulp of it), so that the two angles cannot have been swapped or
// mixed; and where either angle is out of the range, two calls of detail::sincos.
TEST(CppHeaderSincos, PairsAgreeWithSingleAnglesLaneByLane) {
    std::mt19937_64 random(20261217);
    std::uniform_real_distribution<double> exponent(-20, 5), unit(0, 1);
    const auto angle = [&] { return std::pow(10.0, exponent(random)) * (unit(random) < 0.5 ? -1 : 1); };
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x0 = i == 0 ? 1.0e5 : angle(), x1 = i == 0 ? -1.0e5 : angle();
        double s0 = 0, c0 = 0, s1 = 0, c1 = 0, t0 = 0, d0 = 0, t1 = 0, d1 = 0;
        gen::sincos_pair<double>(x0, x1, s0, c0, s1, c1);
        gen::sincos<double>(x0, t0, d0);
        gen::sincos<double>(x1, t1, d1);
#if defined(__FMA__)
        ASSERT_LE(std::fabs(s0 - t0), 2.3e-16 * std::fabs(t0)) << x0;
        ASSERT_LE(std::fabs(c0 - d0), 2.3e-16 * std::fabs(d0)) << x0;
        ASSERT_LE(std::fabs(s1 - t1), 2.3e-16 * std::fabs(t1)) << x1;
        ASSERT_LE(std::fabs(c1 - d1), 2.3e-16 * std::fabs(d1)) << x1;
#else
        ASSERT_EQ(s0, t0) << x0;
        ASSERT_EQ(c0, d0) << x0;
        ASSERT_EQ(s1, t1) << x1;
        ASSERT_EQ(c1, d1) << x1;
#endif
        for (double e : {ulps(s0, sinl(static_cast<long double>(x0))), ulps(c0, cosl(static_cast<long double>(x0))),
                         ulps(s1, sinl(static_cast<long double>(x1))), ulps(c1, cosl(static_cast<long double>(x1)))})
            worst = eomgen::test::worst_of(worst, e);
    }
    EXPECT_LE(worst, 3.0);
    // One angle out of the range (or not a number): each is its own function's.
    for (double far : {1.0000001e5, -3.0e7, 1e300, std::numeric_limits<double>::quiet_NaN()}) {
        double s0 = 0, c0 = 0, s1 = 0, c1 = 0, t = 0, d = 0;
        gen::sincos_pair<double>(0.3, far, s0, c0, s1, c1);
        gen::sincos<double>(0.3, t, d);
        EXPECT_EQ(s0, t);
        EXPECT_EQ(c0, d);
        if (std::isnan(far)) {
            EXPECT_TRUE(std::isnan(s1) && std::isnan(c1));
        } else {
            EXPECT_EQ(s1, std::sin(far)) << far;
            EXPECT_EQ(c1, std::cos(far)) << far;
        }
        gen::sincos_pair<double>(far, -2.0, s1, c1, s0, c0);
        gen::sincos<double>(-2.0, t, d);
        EXPECT_EQ(s0, t);
        EXPECT_EQ(c0, d);
    }
    // Other scalar types: the type's own functions, each angle its own.
    float fs0 = 0, fc0 = 0, fs1 = 0, fc1 = 0;
    gen::sincos_pair<float>(0.3f, -2.5f, fs0, fc0, fs1, fc1);
    EXPECT_EQ(fs0, std::sin(0.3f));
    EXPECT_EQ(fc0, std::cos(0.3f));
    EXPECT_EQ(fs1, std::sin(-2.5f));
    EXPECT_EQ(fc1, std::cos(-2.5f));
}

// detail::lanes, the pairs in which inverse_dynamics_derivatives computes two columns
// at once: every operation lane by lane, for double (SSE2, or the portable code under
// EOMGEN_NO_SIMD) exactly as two doubles would give, and for other scalar types too.
TEST(CppHeaderLanes, OperateLaneByLaneExactlyAsScalars) {
    std::mt19937_64 random(20261217);
    std::uniform_real_distribution<double> value(-3, 3);
    for (int i = 0; i < 1000; ++i) {
        const double a = value(random), b = value(random), c = value(random), d = value(random), k = value(random);
        const gen::lanes<double> x(a, b), y(c, d);
        const gen::lanes<double> sum = x + y, difference = x - y, negated = -x, product = x * y, scaled = k * x,
                                 literal = 2.5 * y, chain = k * x - y * x + (-y);
        EXPECT_EQ(sum.lo(), a + c);
        EXPECT_EQ(sum.hi(), b + d);
        EXPECT_EQ(difference.lo(), a - c);
        EXPECT_EQ(difference.hi(), b - d);
        EXPECT_EQ(negated.lo(), -a);
        EXPECT_EQ(negated.hi(), -b);
        EXPECT_EQ(product.lo(), a * c);
        EXPECT_EQ(product.hi(), b * d);
        EXPECT_EQ(scaled.lo(), k * a);
        EXPECT_EQ(scaled.hi(), k * b);
        EXPECT_EQ(literal.lo(), 2.5 * c);
        EXPECT_EQ(literal.hi(), 2.5 * d);
        EXPECT_EQ(chain.lo(), (k * a - c * a) + (-c));
        EXPECT_EQ(chain.hi(), (k * b - d * b) + (-d));
    }
    // -0.0 stays negative zero lane by lane (a sign flip, not 0 - x).
    EXPECT_TRUE(std::signbit((-gen::lanes<double>(0.0, 1.0)).lo()));
    // Another scalar type: lanes of AutoDiffScalar carry their derivatives.
    using AD = Eigen::AutoDiffScalar<Eigen::Vector2d>;
    const AD u(1.5, 2, 0), v(-0.5, 2, 1);
    const gen::lanes<AD> w = u * gen::lanes<AD>(u, v) + 3.0 * gen::lanes<AD>(v, u);
    EXPECT_DOUBLE_EQ(w.lo().value(), 1.5 * 1.5 + 3.0 * -0.5);
    EXPECT_DOUBLE_EQ(w.lo().derivatives()[0], 2 * 1.5);
    EXPECT_DOUBLE_EQ(w.lo().derivatives()[1], 3.0);
    EXPECT_DOUBLE_EQ(w.hi().value(), 1.5 * -0.5 + 3.0 * 1.5);
    EXPECT_DOUBLE_EQ(w.hi().derivatives()[0], -0.5 + 3.0);
    EXPECT_DOUBLE_EQ(w.hi().derivatives()[1], 1.5);
}

}  // namespace
