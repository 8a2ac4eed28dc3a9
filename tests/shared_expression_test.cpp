// Walks over shared expressions (simplification/shared_expression.hpp) and the
// round-off-aware equality (trig_equal): known answers on small expressions, and
// on a graph whose tree has 2^200 nodes, which only a walk over the graph finishes.
#include <gtest/gtest.h>

#include <vector>

#include "simplification/cse.hpp"
#include "simplification/shared_expression.hpp"
#include "simplification/trig_canonical.hpp"

using namespace eomgen;
using GiNaC::ex;

namespace {

// x_{k+1} = x_k * (x_k + a) + b: each level uses the one below twice, so the tree
// doubles per level while the graph grows by a few nodes.
// Built with GiNaC's constructors, not its operators: `*` asks both factors for
// their return_type, which walks a product as a tree and, depending on GiNaC's
// hash order of the terms, can take 2^levels steps.
ex deep(const GiNaC::symbol& x, const GiNaC::symbol& a, const GiNaC::symbol& b, int levels) {
    ex e = x;
    for (int k = 0; k < levels; ++k) e = GiNaC::add(GiNaC::mul(e, GiNaC::add(e, a)), b);
    return e;
}

}  // namespace

TEST(ExamSharedExpression, TreeSizeCountsSmallTrees) {
    const GiNaC::symbol x("x"), y("y");
    EXPECT_EQ(tree_size(x, 100), 1u);
    EXPECT_EQ(tree_size(x + y, 100), 3u);             // add(x, y)
    EXPECT_EQ(tree_size(GiNaC::sin(x) * y, 100), 4u);  // mul(sin(x), y)
    EXPECT_EQ(tree_size(x + y, 1), 2u);                // past the limit: limit + 1
}

TEST(CheckSharedExpression, TreeSizeOfAnExponentialTreeIsCheap) {
    // Symbols made first shift the serial numbers (and so GiNaC's hash order) of
    // x, a, b: the walk must be cheap in whatever order GiNaC keeps the terms.
    for (int shift = 0; shift < 6; ++shift) {
        SCOPED_TRACE(shift);
        std::vector<GiNaC::symbol> padding(static_cast<size_t>(shift) * 7);
        const GiNaC::symbol x("x"), a("a"), b("b");
        const ex e = deep(x, a, b, 200);
        EXPECT_EQ(tree_size(e, 1000000), 1000001u);
        const std::size_t nodes = graph_size({e});
        EXPECT_GT(nodes, 200u);
        EXPECT_LT(nodes, 2000u);
        const OperationCount c = graph_operation_count({e});
        EXPECT_EQ(c.multiplications, 200);  // one product per level
        // The same count as common-subexpression elimination's program.
        const OperationCount cse = count_operations(eliminate_common_subexpressions({e}));
        EXPECT_EQ(c.multiplications, cse.multiplications);
        EXPECT_EQ(c.additions, cse.additions);
    }
}

TEST(ExamSharedExpression, GraphOperationCountMatchesCountOperationsOnTrees) {
    const GiNaC::symbol x("x"), y("y"), z("z");
    for (const ex& e : {ex(x * y * z + 2 * x), ex(-x * y), ex(x / (y * z)), ex(GiNaC::pow(x, 3) + GiNaC::sin(y)),
                        ex(GiNaC::sqrt(x + y) * z)}) {
        SCOPED_TRACE(e);
        const OperationCount tree = count_operations(e), graph = graph_operation_count({e});
        EXPECT_EQ(graph.multiplications, tree.multiplications);
        EXPECT_EQ(graph.additions, tree.additions);
        EXPECT_EQ(graph.divisions, tree.divisions);
        EXPECT_EQ(graph.calls, tree.calls);
    }
}

TEST(CheckSharedExpression, SubstituteSharedKeepsTheSharingAndEvaluates) {
    // 24 levels (a tree of 2^24 nodes): GiNaC's own product constructor asks its
    // factors' return_type, which walks a tree, so the rebuilt graph is kept to a
    // depth where that stays cheap.
    const GiNaC::symbol x("x"), a("a"), b("b");
    const ex e = deep(x, a, b, 24);
    EXPECT_GT(tree_size(e, 1000000), 1000000u);
    const GiNaC::symbol c("c");
    const ex s = substitute_shared(e, {{a, c}});
    EXPECT_LT(graph_size({s}), 400u);
    // (ex::has walks the tree: 2^200 nodes.) Nothing is left to replace for a, and
    // c is there to be replaced.
    EXPECT_TRUE(GiNaC::are_ex_trivially_equal(substitute_shared(s, {{a, 7}}), s));
    EXPECT_FALSE(GiNaC::are_ex_trivially_equal(substitute_shared(s, {{c, 7}}), s));
    // Every symbol replaced by a number: the whole graph becomes that number.
    const ex small = deep(x, a, b, 3);
    const GiNaC::exmap values{{x, 2}, {a, 1}, {b, -1}};
    EXPECT_TRUE(substitute_shared(small, values).is_equal(small.subs(values)));
    // Functions are evaluated when their argument becomes a number.
    EXPECT_TRUE(substitute_shared(GiNaC::cos(x) + a * GiNaC::sin(x), {{x, 0}}).is_equal(1));
}

TEST(ExamTrigEqual, ExactDataCompareExactly) {
    const GiNaC::symbol t("t"), m("m");
    EXPECT_TRUE(trig_equal(GiNaC::pow(GiNaC::sin(t), 2) * m, m - m * GiNaC::pow(GiNaC::cos(t), 2)));
    // A difference of 1e-30 is a difference when the data are exact.
    EXPECT_FALSE(trig_equal(m * GiNaC::cos(t), m * GiNaC::cos(t) + GiNaC::numeric(1, 1) / GiNaC::pow(10, 30)));
}

TEST(ExamTrigEqual, FloatingPointDataCompareUpToRoundOff) {
    const GiNaC::symbol t("t"), m("m");
    const ex a = GiNaC::numeric(0.3) * m * GiNaC::cos(t) + GiNaC::numeric(2.5);
    // Round-off at 1e-15 relative: equal.
    EXPECT_TRUE(trig_equal(a, a + GiNaC::numeric(3e-15) * m * GiNaC::sin(t)));
    // A term at 1e-6 of the largest coefficient is physics, not round-off.
    EXPECT_FALSE(trig_equal(a, a + GiNaC::numeric(2.5e-6) * m * GiNaC::sin(t)));
    EXPECT_FALSE(trig_equal(a, GiNaC::numeric(0.3) * m * GiNaC::sin(t) + GiNaC::numeric(2.5)));
}
