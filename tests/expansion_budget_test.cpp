// The bound on expansion (simplification/expansion_budget.hpp): an upper bound of
// the terms expand() gives, never below them, and refused before any work when it
// is beyond the limit.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "simplification/expansion_budget.hpp"

using GiNaC::ex;
using GiNaC::symbol;

namespace {

size_t terms_of(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

ex sum_of(const std::vector<symbol>& s, size_t n) {
    ex r = 0;
    for (size_t i = 0; i < n; ++i) r += s[i];
    return r;
}

}  // namespace

TEST(ExpansionBudget, BoundIsExactForDistinctSymbols) {
    const symbol a("a"), b("b"), c("c"), d("d");
    EXPECT_EQ(eomgen::expanded_terms_bound(a), 1);
    EXPECT_EQ(eomgen::expanded_terms_bound((a + b) * (c + d)), 4);
    EXPECT_EQ(eomgen::expanded_terms_bound(GiNaC::pow(a + b, 2)), 3);        // a², ab, b²
    EXPECT_EQ(eomgen::expanded_terms_bound(GiNaC::pow(a + b + c, 3)), 10);   // C(5, 3)
    EXPECT_EQ(eomgen::expanded_terms_bound(GiNaC::sin(GiNaC::pow(a + b, 9))), 1);  // a call is one term
    EXPECT_EQ(eomgen::expanded_terms_bound(GiNaC::pow(a + b, -2) * (c + d)), 2);
}

// Never below what expand() gives, on sums and products that merge and on
// nested powers, where the bound is far above.
TEST(ExpansionBudget, BoundIsNeverBelowTheExpansion) {
    const symbol a("a"), b("b"), c("c"), d("d");
    const std::vector<ex> cases = {
        (a + b) * (a - b),
        GiNaC::pow(GiNaC::pow(a + b, 3) + c, 3),
        GiNaC::pow(a + 2 * b + GiNaC::sin(c), 4) * (a + d),
        GiNaC::pow(GiNaC::pow(GiNaC::pow(a + b, 2) + c, 2) + d, 3) - GiNaC::pow(a, 12),
        (a + b + c) * GiNaC::pow(a + b + c, 5) * (c + d),
    };
    for (const ex& e : cases) {
        const size_t actual = terms_of(e.expand());
        EXPECT_GE(eomgen::expanded_terms_bound(e), static_cast<double>(actual)) << e;
    }
}

// The nested cubes of the hostile-input report: the multinomial count alone is
// 1.2e11, the monomials of degree 81 in 4 symbols C(85, 4) = 2,024,785.
TEST(ExpansionBudget, NestedPowersAreBoundByTheirMonomials) {
    const symbol a("a"), b0("b0"), b1("b1"), b2("b2");
    const ex e = GiNaC::pow(GiNaC::pow(GiNaC::pow(GiNaC::pow(a + b0, 3) + b1, 3) + b2, 3) + b0, 3);
    EXPECT_DOUBLE_EQ(std::round(eomgen::expanded_terms_bound(e)), 2024785.0);
}

TEST(ExpansionBudget, TooLargeIsRefusedBeforeExpanding) {
    std::vector<symbol> s;
    for (int i = 0; i < 20; ++i) s.emplace_back("s" + std::to_string(i));
    const ex big = GiNaC::pow(sum_of(s, 20), 12);  // C(31, 12) = 1.4e8 terms
    const auto start = std::chrono::steady_clock::now();
    try {
        (void)eomgen::bounded_expand(big, "the mass matrix");
        FAIL() << "expanded";
    } catch (const eomgen::ExpressionTooLarge& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("the mass matrix: expanding one expression would give up to 141,120,525 terms"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("more than the 5,000,000 allowed"), std::string::npos) << what;
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
    // Below the limit: the expansion itself.
    const ex small = GiNaC::pow(sum_of(s, 4), 3);
    EXPECT_TRUE((eomgen::bounded_expand(small, "x") - small.expand()).is_zero());
}

TEST(ExpansionBudget, TermsAreWrittenReadably) {
    EXPECT_EQ(eomgen::terms_text(5e6), "5,000,000");
    EXPECT_EQ(eomgen::terms_text(999), "999");
    EXPECT_EQ(eomgen::terms_text(1234567), "1,234,567");
    EXPECT_EQ(eomgen::terms_text(1.2e11), "1.2e+11");
}
