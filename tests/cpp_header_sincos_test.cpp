// detail::sincos of the generated header (templates/cpp_header.hpp.in): every
// function of the header computes its joints' sines and cosines with it. For double
// it reduces the angle by pi/2 in three parts and sums Taylor polynomials; checked
// here against the long-double sinl and cosl (glibc: correctly rounded to far more
// than double's 53 bits), and, outside its range and for the other scalar types,
// for being exactly the type's own sin and cos.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <limits>
#include <random>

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

}  // namespace
