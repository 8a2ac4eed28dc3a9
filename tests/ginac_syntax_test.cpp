// The structural GiNaC-syntax printer (simplification/ginac_syntax.hpp): exact strings
// for small cases, and what it writes reads back through GiNaC's parser as the
// same expression.
#include <gtest/gtest.h>

#include "simplification/ginac_syntax.hpp"

using namespace eomgen;
using GiNaC::ex;

namespace {

ex read_back(const std::string& text, const GiNaC::symtab& table) {
    GiNaC::parser reader(table, true);
    return reader(text);
}

}  // namespace

TEST(ExamGinacSyntax, SmallExpressions) {
    const GiNaC::symbol a("a"), b("b");
    EXPECT_EQ(ginac_syntax(a), "a");
    EXPECT_EQ(ginac_syntax(ex(GiNaC::numeric(3, 20))), "3/20");
    EXPECT_EQ(ginac_syntax(-a), "-a");
    EXPECT_EQ(ginac_syntax(GiNaC::pow(a, 2)), "a^2");
    EXPECT_EQ(ginac_syntax(GiNaC::sqrt(a)), "sqrt(a)");
    EXPECT_EQ(ginac_syntax(a / b), "a/b");
    EXPECT_EQ(ginac_syntax(a / 2), "a/2");
    EXPECT_EQ(ginac_syntax(-3 * a / (2 * b)), "-3*a/(2*b)");
    EXPECT_EQ(ginac_syntax(GiNaC::sin(a)), "sin(a)");
    // Sums are ordered by a structural key (a hash of names and shape), not
    // alphabetically: either order, but the same one every time.
    const std::string sum = ginac_syntax(GiNaC::pow(a + b, -1));
    EXPECT_TRUE(sum == "1/(a+b)" || sum == "1/(b+a)") << sum;
    EXPECT_EQ(ginac_syntax(GiNaC::pow(a + b, -1)), sum);
}

TEST(CheckGinacSyntax, ReadsBackAsTheSameExpression) {
    const GiNaC::symbol a("a"), b("b"), theta1("theta1"), theta1_dot("theta1_dot");
    const GiNaC::symtab table{{"a", a}, {"b", b}, {"theta1", theta1}, {"theta1_dot", theta1_dot}};
    const std::vector<ex> cases = {
        a * b - 3 * a / (2 * b),
        -GiNaC::numeric(1, 2) * a * GiNaC::pow(theta1_dot, 2) * GiNaC::sin(theta1 - b),
        GiNaC::pow(a - b, 3) * GiNaC::pow(a + 2 * b, -2),
        (a - b) * (a + b) * theta1,
        GiNaC::numeric(0.0436271234) * a - GiNaC::numeric(-1.5e-12) * b,
        GiNaC::cos(2 * theta1 + GiNaC::Pi / 3) / GiNaC::sqrt(a * a + b * b),
        -GiNaC::pow(a, -1) + GiNaC::exp(-a * b),
        GiNaC::pow(-a, GiNaC::numeric(1, 3)),
    };
    for (const ex& e : cases) {
        const std::string text = ginac_syntax(e);
        SCOPED_TRACE(text);
        // Exact numbers come back exactly; floating-point ones are written as the
        // nearest double, so they come back to double precision.
        const ex difference = (read_back(text, table) - e).expand();
        const ex at = GiNaC::evalf(difference.subs(GiNaC::lst{a, b, theta1, theta1_dot}, GiNaC::lst{0.7, 1.3, 0.4, -0.9}));
        ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(at));
        EXPECT_LT(std::abs(GiNaC::ex_to<GiNaC::numeric>(at).to_double()), 1e-15);
        if (text.find('.') == std::string::npos) {
            EXPECT_TRUE(difference.is_zero());
        }
    }
}

// The order of the operands follows names and shape only: two expressions built in
// different orders print the same.
TEST(CheckGinacSyntax, OrderDependsOnStructureOnly) {
    const GiNaC::symbol x("x"), y("y"), z("z");
    const ex one = x * y + z * GiNaC::sin(x) - 2 * y;
    const ex two = -2 * y + GiNaC::sin(x) * z + y * x;
    EXPECT_EQ(ginac_syntax(one), ginac_syntax(two));
}
