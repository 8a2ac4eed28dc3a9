// Rounding noise removal (simplification/inexact_numbers): what is left of an
// exact cancellation goes, and nothing else does, whatever the scale of the terms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "simplification/inexact_numbers.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

const GiNaC::symbol x("x"), y("y"), w("w"), z("z");

double at(const ex& e) {
    const ex v = GiNaC::evalf(e.subs(GiNaC::lst{x, y, w, z}, GiNaC::lst{0.3, 0.7, -1.1, 0.45}));
    EXPECT_TRUE(GiNaC::is_a<numeric>(v)) << v;
    return GiNaC::ex_to<numeric>(v).to_double();
}

ex fl(const char* text) { return numeric(text); }

// a and b agree in value (the coefficients are rounded to 30 digits).
bool same_value(const ex& a, const ex& b) {
    const double u = at(a), v = at(b);
    return std::abs(u - v) <= 1e-15 * std::max(std::abs(u), std::abs(v));
}

// The value before and after, relative to the value.
double relative_change(const ex& e) {
    const double before = at(e), after = at(eomgen::without_rounding_noise(e));
    return std::abs(after - before) / std::max(1e-300, std::abs(before));
}

// A small coefficient on a large term is no noise: GiNaC writes such sums when
// exact and floating-point data mix (the Lagrange mass matrix of a CAD chain lost
// terms like this one while a coefficient decided, and disagreed with Newton-Euler).
TEST(InexactNumbers, SmallCoefficientOnALargeTermIsKept) {
    const ex e = fl("1.0e-5") * (fl("1.0e14") + x) * (fl("1.0e13") + y) - fl("8.0e21") * z;
    EXPECT_LT(relative_change(e), 1e-14);
}

// Terms of 1e-26 in a sum that a product scales up again are no noise either.
TEST(InexactNumbers, TinyTermsScaledUpLaterAreKept) {
    const ex e = (fl("1.0e-26") * x + fl("3.0e-26") * y) * (fl("1.0e26") * w + fl("2.0e26") * z);
    EXPECT_LT(relative_change(e), 1e-14);
    EXPECT_FALSE(eomgen::without_rounding_noise(e).is_zero());
}

// A term 1e-41 of its neighbour is what 40-digit arithmetic leaves of a cancellation.
TEST(InexactNumbers, ResidueOfACancellationGoes) {
    const ex e = fl("1.0e-41") * x * y + fl("0.5") * GiNaC::cos(y) + fl("2.0e-42");
    const ex r = eomgen::without_rounding_noise(e);
    EXPECT_FALSE(r.has(x)) << r;
    EXPECT_EQ(r.nops(), 2u) << r;  // 0.5 * cos(y)
    EXPECT_TRUE(same_value(r, fl("0.5") * GiNaC::cos(y))) << r;
}

// Inside a function argument and a product too, each node once.
TEST(InexactNumbers, ResidueGoesAtEveryLevel) {
    const ex inner = fl("1.5") * x + fl("3.0e-44") * y;
    const ex e = GiNaC::sin(inner) * (w + fl("1.0e-40") * z) + GiNaC::pow(inner, 2);
    const ex r = eomgen::without_rounding_noise(e);
    EXPECT_FALSE(r.has(y)) << r;
    EXPECT_FALSE(r.has(z)) << r;
    const ex clean = fl("1.5") * x;
    EXPECT_TRUE(same_value(r, GiNaC::sin(clean) * w + GiNaC::pow(clean, 2))) << r;
}

// A result that is all noise beside the other results is 0; the others stay.
TEST(InexactNumbers, ResultThatIsAllNoiseAmongResultsIsZero) {
    const std::vector<ex> r = eomgen::without_rounding_noise(
        std::vector<ex>{fl("1.0e-41") * GiNaC::cos(x) + fl("3.0e-42") * y, fl("0.25") * GiNaC::sin(x), fl("2.0e-40")});
    ASSERT_EQ(r.size(), 3u);
    EXPECT_TRUE(r[0].is_zero()) << r[0];
    EXPECT_TRUE(same_value(r[1], fl("0.25") * GiNaC::sin(x))) << r[1];
    EXPECT_TRUE(r[2].is_zero()) << r[2];
}

// Exact numbers are never touched, however small.
TEST(InexactNumbers, ExactExpressionsAreUnchanged) {
    const ex e = GiNaC::pow(numeric(10), -40) * x + y;
    EXPECT_TRUE(eomgen::without_rounding_noise(e).is_equal(e));
    const std::vector<ex> r = eomgen::without_rounding_noise(std::vector<ex>{GiNaC::pow(numeric(10), -40) * x, y});
    EXPECT_TRUE(r[0].is_equal(GiNaC::pow(numeric(10), -40) * x));
}

// The temporaries of a program have the values of their definitions: a term over
// a large temporary is measured by it, not as 1.
TEST(InexactNumbers, TemporariesAreMeasuredByTheirDefinitions) {
    const GiNaC::symbol t("t");
    eomgen::Magnitudes magnitudes;
    magnitudes.set(t, 1e30);
    const ex r = eomgen::without_rounding_noise(fl("1.0e-24") * t + fl("1.0e5") * x, &magnitudes);
    EXPECT_TRUE(r.has(t)) << r;
    eomgen::Magnitudes unit;
    unit.set(t, 1.0);
    const ex s = eomgen::without_rounding_noise(fl("1.0e-24") * t + fl("1.0e5") * x, &unit);
    EXPECT_FALSE(s.has(t)) << s;
}

// Shortest text that reads back as the same double.
// Exact arithmetic carried out in floating point gives 2.0 in one run and 2 in the
// next (in GiNaC's varying order of combining terms): the short fractions become
// exact, genuinely inexact values stay.
TEST(InexactNumbers, ShortFractionsBecomeExact) {
    const ex half = eomgen::to_working_precision(ex(numeric(1, 2)));
    const ex two = eomgen::to_working_precision(ex(numeric(2)));
    const ex fiftieth = eomgen::to_working_precision(ex(numeric(1, 50)));
    ASSERT_TRUE(eomgen::is_inexact(GiNaC::ex_to<numeric>(two)));
    const ex sin_typed_right_angle = eomgen::to_working_precision(GiNaC::sin(ex(numeric(15707963268LL, 10000000000LL))));
    const std::vector<ex> in = {two * x * y + half * w, fiftieth * x - z * sin_typed_right_angle,
                                GiNaC::sin(two * x) * (x + half), ex(0)};
    const std::vector<ex> out = eomgen::with_short_fractions(in);
    EXPECT_TRUE(out[0].is_equal(2 * x * y + w / 2)) << out[0];
    EXPECT_TRUE((out[1] - x / 50).has(z)) << out[1];
    EXPECT_TRUE(out[1].coeff(x, 1).is_equal(numeric(1, 50))) << out[1];
    // sin(1.5707963268) = 1 - 1.3e-23: kept as it is.
    const ex kept = out[1].coeff(z, 1);
    ASSERT_TRUE(GiNaC::is_a<numeric>(kept)) << out[1];
    EXPECT_TRUE(eomgen::is_inexact(GiNaC::ex_to<numeric>(kept)));
    EXPECT_LT(std::abs(GiNaC::ex_to<numeric>(kept).to_double() + 1), 1e-15);
    EXPECT_TRUE(out[2].is_equal(GiNaC::sin(2 * x) * (x + numeric(1, 2)))) << out[2];
    EXPECT_TRUE(out[3].is_zero());
    // A large float is an integer to within its digits: it stays a float (a product
    // of such integers made exact would not fit a double when written).
    const ex large = eomgen::to_working_precision(ex(numeric("4.66395107782310234737825274303762213760e53")));
    const ex large_out = eomgen::with_short_fractions({large * x})[0];
    EXPECT_TRUE(eomgen::is_inexact(GiNaC::ex_to<numeric>(large_out.coeff(x, 1)))) << large_out;
    // Printed the same whichever way a run had it.
    EXPECT_TRUE(eomgen::with_short_fractions({2 * x * y + w / 2})[0].is_equal(out[0]));
}

// A CAD coefficient such as 1.853239271 · 0.5 comes out as the exact fraction
// 1853239271/2000000000 in one run and as a float in another (the order in which
// GiNaC combined exact and floating terms): the documents write both as the same
// decimal. Short fractions (a half, three thousandths, a third) stay fractions.
TEST(InexactNumbers, LongDecimalFractionsAreWrittenAsDecimals) {
    EXPECT_TRUE(eomgen::written_as_decimal(numeric(1853239271, 2000000000)));
    EXPECT_TRUE(eomgen::written_as_decimal(numeric(-1889048421, 500000000)));
    EXPECT_TRUE(eomgen::written_as_decimal(GiNaC::ex_to<numeric>(eomgen::to_working_precision(ex(numeric(1, 3))))));
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(1, 2)));
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(3, 1000)));
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(7, 1000000)));
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(1, 3)));
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(1, 3000000000LL)));  // not a decimal
    EXPECT_FALSE(eomgen::written_as_decimal(numeric(12)));
}

TEST(InexactNumbers, ShortestDoubleText) {
    EXPECT_EQ(eomgen::shortest_double_text(0.1), "0.1");
    EXPECT_EQ(eomgen::shortest_double_text(1.0), "1.0");
    EXPECT_EQ(eomgen::shortest_double_text(0.0436271234), "0.0436271234");
    EXPECT_EQ(std::strtod(eomgen::shortest_double_text(M_PI).c_str(), nullptr), M_PI);
}

}  // namespace
