// share_common_operands (common_operands.hpp): shared partial sums and products
// become temporaries of their own; the values stay the same (evaluated against the
// input program, temporary by temporary, at random points), the operation count
// never grows, and the result is a valid program (each temporary read only after
// its definition) whatever the input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "simplification/canonical_order.hpp"
#include "simplification/common_operands.hpp"
#include "simplification/cse.hpp"
#include "simplification/program_transforms.hpp"
#include "support/program_values.hpp"

namespace eomgen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

std::vector<double> evaluate(const Program& p, const GiNaC::exmap& point) { return test::program_values(p, point); }

// Every temporary is defined once and read only after its definition; the outputs
// read only temporaries and `inputs`.
void expect_valid(const Program& p, const std::vector<symbol>& inputs) {
    std::set<ex, GiNaC::ex_is_less> known(inputs.begin(), inputs.end());
    std::function<void(const ex&, const std::string&)> check = [&](const ex& e, const std::string& where) {
        if (GiNaC::is_a<symbol>(e)) {
            EXPECT_TRUE(known.count(e)) << e << " read before its definition in " << where;
            return;
        }
        for (size_t i = 0; i < e.nops(); ++i) check(e.op(i), where);
    };
    ASSERT_EQ(p.temps.size(), p.definitions.size());
    for (size_t i = 0; i < p.temps.size(); ++i) {
        check(p.definitions[i], "definition " + std::to_string(i));
        EXPECT_TRUE(known.insert(p.temps[i]).second) << p.temps[i] << " defined twice";
    }
    for (const ex& o : p.outputs) check(o, "an output");
}

long total(const Program& p) { return total_operations(count_operations(p)); }

bool defines(const Program& p, const ex& value) {
    for (const ex& d : p.definitions)
        if ((d - value).expand().is_zero()) return true;
    return false;
}

TEST(CommonOperands, SharesAPartialProductOfSeveralProducts) {
    const symbol a("a"), b("b"), c("c"), d("d"), e("e");
    const Program in = eliminate_common_subexpressions({a * b * c, a * b * d, 2 * a * b * e});
    ASSERT_EQ(count_operations(in).multiplications, 7);
    const Program out = share_common_operands(in);
    expect_valid(out, {a, b, c, d, e});
    EXPECT_TRUE(defines(out, a * b));
    EXPECT_EQ(count_operations(out).multiplications, 5);  // a*b once, then one or two each
    const GiNaC::exmap point{{a, 0.3}, {b, -1.7}, {c, 2.1}, {d, 0.9}, {e, -0.4}};
    const auto x = evaluate(in, point), y = evaluate(out, point);
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-14);
}

TEST(CommonOperands, SharesAPartialSumWhateverItsSign) {
    const symbol x("x"), y("y"), z("z"), w("w"), v("v");
    // x + y in the first two, -(x + y) in the third.
    const Program in = eliminate_common_subexpressions({x + y + z, w + x + y, v - x - y});
    ASSERT_EQ(count_operations(in).additions, 6);
    const Program out = share_common_operands(in);
    expect_valid(out, {x, y, z, w, v});
    EXPECT_TRUE(defines(out, x + y));
    EXPECT_EQ(count_operations(out).additions, 4);
    const GiNaC::exmap point{{x, 0.3}, {y, -1.7}, {z, 2.1}, {w, 0.9}, {v, -0.4}};
    const auto a = evaluate(in, point), b = evaluate(out, point);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-14);
}

TEST(CommonOperands, SharesTermsWithTheSameCoefficientsOnly) {
    const symbol x("x"), y("y"), z("z"), w("w");
    const ex cx = GiNaC::numeric(4318, 10000), cy = GiNaC::numeric(203, 10000);
    Program in;  // outputs only, as they are
    in.outputs = {cx * x + cy * y + z, w - cx * x - cy * y, cx * x + 2 * cy * y};
    const Program out = share_common_operands(in);
    expect_valid(out, {x, y, z, w});
    EXPECT_TRUE(defines(out, cx * x + cy * y));
    // cx x + cy y once for the first two; the third (other coefficients) as it was.
    EXPECT_EQ(count_operations(out).multiplications, count_operations(in).multiplications - 2);
    EXPECT_EQ(count_operations(out).additions, count_operations(in).additions - 1);
    const GiNaC::exmap point{{x, 0.3}, {y, -1.7}, {z, 2.1}, {w, 0.9}};
    const auto a = evaluate(in, point), b = evaluate(out, point);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-14);
}

TEST(CommonOperands, NothingSharedLeavesTheProgramAsItIs) {
    const symbol x("x"), y("y"), z("z");
    const Program in = eliminate_common_subexpressions({x * y + z, x - y * z});
    const Program out = share_common_operands(in);
    EXPECT_EQ(out.temps.size(), in.temps.size());
    EXPECT_EQ(total(out), total(in));
}

// Random sums of products with integer and CAD-precision coefficients, sums inside
// products, powers and calls, over a few symbols (so that operands repeat).
class RandomExpressions {
public:
    explicit RandomExpressions(unsigned seed) : rng_(seed) {
        for (int i = 0; i < 6; ++i) symbols_.emplace_back("s" + std::to_string(i));
    }
    ex make(int depth) {
        const int kind = depth <= 0 ? 0 : pick(0, 5);
        if (kind <= 1) return leaf();
        if (kind == 2 || kind == 3) {  // sum
            ex s = 0;
            for (int i = pick(2, 5); i-- > 0;) s += coefficient() * make(depth - 1);
            return s;
        }
        if (kind == 4) {  // product
            ex p = coefficient();
            for (int i = pick(2, 4); i-- > 0;) p *= make(depth - 1);
            return p;
        }
        return pick(0, 1) ? ex(GiNaC::sin(make(depth - 1))) : ex(GiNaC::pow(make(depth - 1), 2));
    }
    const std::vector<symbol>& symbols() const { return symbols_; }
    double value() { return std::uniform_real_distribution<double>(-1.5, 1.5)(rng_); }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    ex leaf() { return symbols_[static_cast<size_t>(pick(0, static_cast<int>(symbols_.size()) - 1))]; }
    ex coefficient() {
        switch (pick(0, 4)) {
            case 0: return -1;
            case 1: return 2;
            case 2: return GiNaC::numeric(0.0436271234);
            default: return 1;
        }
    }
    std::mt19937 rng_;
    std::vector<symbol> symbols_;
};

TEST(CommonOperands, RandomProgramsKeepTheirValuesAndNeverGetMoreOperations) {
    long before = 0, after = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        RandomExpressions r(seed);
        std::vector<ex> outputs;
        for (int i = 0; i < 6; ++i) outputs.push_back(r.make(4));
        // As eliminate_common_subexpressions gives it, and as it is ready for code.
        const Program cse = eliminate_common_subexpressions(outputs);
        const Program ready = prepare_for_code(cse, "x");
        for (const Program* input : {&cse, &ready}) {
            const Program& in = *input;
            const Program out = share_common_operands(in);
            expect_valid(out, r.symbols());
            EXPECT_LE(total(out), total(in)) << "seed " << seed;
            before += total(in);
            after += total(out);
            for (int k = 0; k < 3; ++k) {
                GiNaC::exmap point;
                for (const symbol& s : r.symbols()) point[s] = r.value();
                const auto x = evaluate(in, point), y = evaluate(out, point);
                ASSERT_EQ(x.size(), y.size());
                for (size_t i = 0; i < x.size(); ++i)
                    EXPECT_NEAR(x[i], y[i], 1e-12 * (1 + std::abs(x[i]))) << "seed " << seed << ", output " << i;
            }
            // Ready for code again (ordered and named only where the input was ready
            // for code, as the code plan does): the same values.
            const Program prepared = input == &cse ? prepare_for_code(out, "x") : order_for_code(out, "x");
            expect_valid(prepared, r.symbols());
            GiNaC::exmap point;
            for (const symbol& s : r.symbols()) point[s] = r.value();
            const auto x = evaluate(in, point), y = evaluate(prepared, point);
            for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], 1e-12 * (1 + std::abs(x[i])));
        }
    }
    EXPECT_LT(after, before) << "random programs over six symbols share some partial sums or products";
}

// The program as CanonicalOrder keys (symbols by name): the same for the same
// program, whatever order GiNaC keeps its sums and products in.
std::vector<std::uint64_t> structure(const Program& p) {
    CanonicalOrder order;
    std::vector<std::uint64_t> keys;
    for (size_t i = 0; i < p.temps.size(); ++i) {
        keys.push_back(order.key(p.temps[i]));
        keys.push_back(order.key(p.definitions[i]));
    }
    for (const ex& o : p.outputs) keys.push_back(order.key(o));
    return keys;
}

TEST(CommonOperands, SameProgramSameResult) {
    RandomExpressions r(7);
    std::vector<ex> outputs;
    for (int i = 0; i < 8; ++i) outputs.push_back(r.make(4));
    const Program in = prepare_for_code(eliminate_common_subexpressions(outputs), "x");
    const Program first = order_for_code(share_common_operands(in), "x");
    const Program second = order_for_code(share_common_operands(in), "x");
    EXPECT_LT(total(first), total(in));
    EXPECT_EQ(structure(first), structure(second));
}

TEST(CommonOperands, NodesBeyondTheLimitsAreLeftAlone) {
    const symbol a("a"), b("b"), c("c"), d("d");
    const Program in = eliminate_common_subexpressions({a * b * c, a * b * d});
    CommonOperandLimits none;
    none.max_operands = 1;
    EXPECT_EQ(total(share_common_operands(in, "_o", none)), total(in));
    CommonOperandLimits few;
    few.max_pairs = 3;  // the first product's three pairs, not the second's
    EXPECT_EQ(total(share_common_operands(in, "_o", few)), total(in));
    EXPECT_LT(total(share_common_operands(in)), total(in));
}

}  // namespace
}  // namespace eomgen
