// Same input, same bytes, whatever GiNaC's hash order (simplification/
// canonical_order.hpp, simplification/inexact_numbers.hpp): the two forms GiNaC may
// give one product, c (x - y) z and -c (y - x) z, are keyed, written, counted and
// shared alike; expressions built from symbols created in another order print the
// same; floating-point rounding beyond the double is removed.
#include <gtest/gtest.h>

#include "emitters/cpp_expression.hpp"
#include "simplification/ginac_syntax.hpp"
#include "emitters/latex_syntax.hpp"
#include "simplification/canonical_order.hpp"
#include "simplification/cse.hpp"
#include "simplification/inexact_numbers.hpp"
#include "simplification/program_transforms.hpp"
#include "simplification/trig_canonical.hpp"

using namespace eomgen;
using GiNaC::ex;

namespace {

// c * (a + b) * z exactly as given: held, so that GiNaC does not move the sign of
// the sum (which it does, in its hash order, when it evaluates a product).
ex held_product(const ex& c, const ex& sum, const ex& z) {
    return GiNaC::mul(GiNaC::exvector{c, sum, z}).hold();
}

std::string latex(const ex& e) {
    CanonicalOrder order;
    return LatexSyntax(order, [](const GiNaC::symbol& s) { return s.get_name(); })(e);
}

void name_symbols(const ex& e, SymbolNames& names) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) names[e] = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
    for (size_t i = 0; i < e.nops(); ++i) name_symbols(e.op(i), names);
}

std::string program_text(const Program& p) {
    SymbolNames names;
    std::string out;
    for (const auto& t : p.temps) names[t] = t.get_name();
    for (const auto& d : p.definitions) name_symbols(d, names);
    for (const auto& o : p.outputs) name_symbols(o, names);
    for (size_t i = 0; i < p.temps.size(); ++i) out += p.temps[i].get_name() + " = " + cpp_expression(p.definitions[i], names) + ";\n";
    for (const auto& o : p.outputs) out += "out = " + cpp_expression(o, names) + ";\n";
    return out;
}

}  // namespace

TEST(CheckCanonicalOrder, SignVariantsOfAProductAreOneExpression) {
    const GiNaC::symbol x("x"), y("y"), z("z"), a("a");
    const ex one = held_product(3, x - y, z), other = held_product(-3, y - x, z);
    ASSERT_FALSE(one.is_equal(other)) << "the two forms must differ for GiNaC, or this tests nothing";
    ASSERT_TRUE((one - other).expand().is_zero());
    CanonicalOrder order;
    EXPECT_EQ(order.key(one), order.key(other));
    EXPECT_EQ(order.magnitude(one), order.magnitude(-other));
    EXPECT_EQ(ginac_syntax(one), ginac_syntax(other));
    EXPECT_EQ(latex(one), latex(other));
    SymbolNames names{{x, "x"}, {y, "y"}, {z, "z"}, {a, "a"}};
    EXPECT_EQ(cpp_expression(one, names), cpp_expression(other, names));
    // Inside sums, and counted alike.
    const ex s1 = GiNaC::add(GiNaC::exvector{a, one}), s2 = GiNaC::add(GiNaC::exvector{a, other});
    EXPECT_EQ(ginac_syntax(s1), ginac_syntax(s2));
    EXPECT_EQ(cpp_expression(s1, names), cpp_expression(s2, names));
    EXPECT_EQ(count_operations(s1).additions, count_operations(s2).additions);
    EXPECT_EQ(count_operations(s1).multiplications, count_operations(s2).multiplications);
    // The written form starts the sum with a positive term.
    EXPECT_EQ(ginac_syntax(one).find("(-"), std::string::npos) << ginac_syntax(one);
    EXPECT_EQ(ginac_syntax(other).find("(-"), std::string::npos) << ginac_syntax(other);
}

TEST(CheckCanonicalOrder, SubexpressionsAreSharedUpToSign) {
    const GiNaC::symbol x("x"), y("y"), a("a"), b("b");
    const std::vector<ex> outputs{a + x * y * GiNaC::sin(a), b - x * y * GiNaC::sin(a)};
    const Program p = eliminate_common_subexpressions(outputs, "t");
    // sin(a) and x*y*sin(a): one temporary each, the second used with both signs.
    EXPECT_EQ(p.temps.size(), 2u) << program_text(p);
    const auto back = inline_program(p);
    for (size_t i = 0; i < outputs.size(); ++i) EXPECT_TRUE((back[i] - outputs[i]).expand().is_zero());
}

TEST(CheckCanonicalOrder, TheCreationOrderOfSymbolsDoesNotReachTheOutput) {
    // GiNaC hashes symbols by serial number, i.e. by the order of their creation:
    // the same expression over symbols made in the other order is ordered (and
    // signed) differently inside GiNaC, and must be written the same.
    auto build = [](bool reversed) {
        std::vector<GiNaC::symbol> s(6);
        const char* names[] = {"q1", "q2", "q3", "m1", "l1", "g"};
        if (reversed)
            for (int i = 5; i >= 0; --i) s[i] = GiNaC::symbol(names[i]);
        else
            for (int i = 0; i < 6; ++i) s[i] = GiNaC::symbol(names[i]);
        const ex q1 = s[0], q2 = s[1], q3 = s[2], m1 = s[3], l1 = s[4], g = s[5];
        std::vector<ex> out{(m1 - l1) * (q1 - q2) * GiNaC::cos(q2 - q1) + g * (l1 - q3) * (q3 - q1),
                            GiNaC::pow(q2 - q3, 2) * (m1 - g) - (l1 - m1) * GiNaC::sin(q3 - q2 + q1),
                            (q1 - q2) * (q2 - q3) * (q3 - q1) * ex(GiNaC::numeric(7, 3))};
        const Program p = prepare_for_code(eliminate_common_subexpressions(out, "t"), "x");
        std::string text = program_text(p);
        for (const auto& e : out) text += ginac_syntax(e) + "\n" + ginac_syntax(trig_canonical(e)) + "\n";
        return text;
    };
    EXPECT_EQ(build(false), build(true));
}

TEST(CheckInexactNumbers, RoundingBeyondTheDoubleIsRemoved) {
    const GiNaC::symbol x("x"), y("y");
    const ex third = to_working_precision(ex(GiNaC::numeric(1, 3)));
    const ex nearly = third + to_working_precision(ex(GiNaC::numeric(1, 1000000)) * GiNaC::pow(10, -33));
    ASSERT_FALSE(third.is_equal(nearly));
    // Equal up to their 30th digit: the same number afterwards.
    EXPECT_TRUE(without_rounding_noise(third * x).is_equal(without_rounding_noise(nearly * x)));
    // What is left of a cancellation goes; real terms stay.
    const ex residue = to_working_precision(ex(GiNaC::pow(10, -45)));
    EXPECT_TRUE(without_rounding_noise(residue * x + third * y).is_equal(without_rounding_noise(third * y)));
    EXPECT_FALSE(without_rounding_noise(to_working_precision(ex(GiNaC::pow(10, -20))) * x + y).is_equal(y));
    // Exact expressions come back as they are.
    const ex exact = GiNaC::numeric(1, 3) * x + GiNaC::pow(10, -60) * y;
    EXPECT_TRUE(without_rounding_noise(exact).is_equal(exact));
    // And inexact numbers are written as the nearest double.
    EXPECT_EQ(ginac_syntax(third), "0.3333333333333333");
    EXPECT_EQ(shortest_double_text(2), "2.0");
}

TEST(CheckCanonicalOrder, EliminationKeepsTheValueOfRandomExpressions) {
    // Random expressions full of sums inside products (in both of GiNaC's forms,
    // held), shared subexpressions and repeated ones up to sign: the program of the
    // elimination, substituted back, is the same expression.
    std::vector<GiNaC::symbol> x;
    for (int i = 0; i < 5; ++i) x.emplace_back("x" + std::to_string(i));
    unsigned state = 12345;
    auto next = [&](unsigned n) {
        state = state * 1103515245u + 12345u;
        return (state >> 16) % n;
    };
    std::vector<ex> pool;
    for (const auto& s : x) pool.push_back(s);
    for (int step = 0; step < 40; ++step) {
        const ex a = pool[next(pool.size())], b = pool[next(pool.size())], c = pool[next(pool.size())];
        const int k = static_cast<int>(next(3)) - 1;  // -1, 0, 1
        ex e;
        switch (next(6)) {
            case 0: e = a + b * (k ? k : 2); break;
            case 1: e = a - b; break;
            case 2: e = held_product(ex(k ? 3 * k : 5), a - b, c); break;
            case 3: e = a * b * ex(GiNaC::numeric(-1, 2)); break;
            case 4: e = GiNaC::sin(a - b) * c; break;
            default: e = GiNaC::pow(b - a, 2 + next(2)) * c; break;
        }
        if (GiNaC::is_a<GiNaC::numeric>(e) || e.is_zero()) continue;
        pool.push_back(e);
    }
    std::vector<ex> outputs(pool.end() - 12, pool.end());
    const Program p = eliminate_common_subexpressions(outputs, "t");
    const auto back = inline_program(p);
    GiNaC::exmap values;
    for (size_t i = 0; i < x.size(); ++i) values[x[i]] = GiNaC::numeric(static_cast<int>(i) + 2, 7);
    for (size_t i = 0; i < outputs.size(); ++i) {
        const ex difference = GiNaC::evalf((back[i] - outputs[i]).subs(values));
        const ex scale = GiNaC::evalf(outputs[i].subs(values));
        ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(difference));
        EXPECT_LE(std::abs(GiNaC::ex_to<GiNaC::numeric>(difference).to_double()),
                  1e-9 * (1 + std::abs(GiNaC::ex_to<GiNaC::numeric>(scale).to_double())))
            << "output " << i;
    }
    // And so is the code-ready program.
    const Program q = prepare_for_code(p, "x");
    const auto code = inline_program(q);
    for (size_t i = 0; i < outputs.size(); ++i) {
        const ex difference = GiNaC::evalf((code[i] - outputs[i]).subs(values));
        const ex scale = GiNaC::evalf(outputs[i].subs(values));
        EXPECT_LE(std::abs(GiNaC::ex_to<GiNaC::numeric>(difference).to_double()),
                  1e-9 * (1 + std::abs(GiNaC::ex_to<GiNaC::numeric>(scale).to_double())))
            << "code output " << i;
    }
}
