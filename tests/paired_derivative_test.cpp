// The forward-mode derivative two directions per value (paired_derivative.hpp):
// evaluated lane by lane, each lane is the derivative along its own direction, as
// differentiate_program gives it; directions whose derivatives are all 0 are in no
// pair, and the directions that share the most tangents share a value.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "simplification/paired_derivative.hpp"
#include "simplification/program_derivative.hpp"

namespace eomgen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;
using Pair = std::pair<double, double>;

// The value of e, lane by lane: a scalar is the same in both lanes, lanes(a, b) is
// (a, b), and sums, products, powers and calls are taken in each lane.
Pair evaluate(const ex& e, const std::map<ex, Pair, GiNaC::ex_is_less>& values) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
        const double v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
        return {v, v};
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) return values.at(e);
    if (is_lanes_call(e)) return {evaluate(e.op(0), values).first, evaluate(e.op(1), values).second};
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        const bool sum = GiNaC::is_a<GiNaC::add>(e);
        Pair r = sum ? Pair{0, 0} : Pair{1, 1};
        for (size_t i = 0; i < e.nops(); ++i) {
            const Pair x = evaluate(e.op(i), values);
            r = sum ? Pair{r.first + x.first, r.second + x.second} : Pair{r.first * x.first, r.second * x.second};
        }
        return r;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const Pair b = evaluate(e.op(0), values), n = evaluate(e.op(1), values);
        return {std::pow(b.first, n.first), std::pow(b.second, n.second)};
    }
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const Pair x = evaluate(e.op(0), values);
    if (name == "sin") return {std::sin(x.first), std::sin(x.second)};
    if (name == "cos") return {std::cos(x.first), std::cos(x.second)};
    ADD_FAILURE() << "unexpected " << e;
    return {0, 0};
}

// The outputs of `p` with its inputs at `inputs`.
std::vector<Pair> run(const Program& p, std::map<ex, Pair, GiNaC::ex_is_less> values) {
    for (size_t i = 0; i < p.temps.size(); ++i) values[p.temps[i]] = evaluate(p.definitions[i], values);
    std::vector<Pair> out;
    for (const auto& o : p.outputs) out.push_back(evaluate(o, values));
    return out;
}

TEST(PairedDerivative, EachLaneIsTheDerivativeAlongItsDirection) {
    // A small recursion: shared temporaries, a sine and a cosine, a square, inputs
    // that enter late; q3 does not enter at all.
    const symbol q1("q1"), q2("q2"), q3("q3"), u1("u1"), u2("u2"), t0("t0"), t1("t1"), t2("t2"), t3("t3");
    Program p;
    p.temps = {t0, t1, t2, t3};
    p.definitions = {GiNaC::sin(q1) * u1, t0 * u2 + GiNaC::pow(q2, 2), GiNaC::cos(q2) * t1 - 3 * t0,
                     t2 * t1 + u1 * u2};
    p.outputs = {t3 + t0, t2 * q1, u2 * GiNaC::cos(q1 + q2)};
    const std::vector<symbol> variables = {q1, q2, q3, u1, u2};
    const ForwardTangents tangents = forward_tangents(p, variables, "_t");
    const Program scalar = differentiate_program(p, variables, tangents);
    const std::optional<PairedProgram> paired = pair_tangents(p, variables, tangents, "_p");
    ASSERT_TRUE(paired.has_value());

    // q3: no pair. The others: two pairs of two.
    std::set<int> seen;
    for (const auto& [k1, k2] : paired->directions) {
        seen.insert(k1);
        if (k2 >= 0) seen.insert(k2);
    }
    EXPECT_EQ(seen, (std::set<int>{0, 1, 3, 4}));
    EXPECT_EQ(paired->directions.size(), 2u);
    // Every temporary that holds a pair is one of the pairs' tangents.
    const GiNaC::exset pairs = paired_temporaries(paired->program);
    EXPECT_EQ(pairs.size(), paired->program.temps.size() - p.temps.size());
    for (size_t i = 0; i < p.temps.size(); ++i) EXPECT_FALSE(pairs.count(paired->program.temps[i]));

    const std::map<ex, Pair, GiNaC::ex_is_less> at = {
        {q1, {0.7, 0.7}}, {q2, {-1.3, -1.3}}, {q3, {0.4, 0.4}}, {u1, {2.1, 2.1}}, {u2, {-0.6, -0.6}}};
    const std::vector<Pair> expected = run(scalar, at), got = run(paired->program, at);
    const size_t n_out = p.outputs.size();
    ASSERT_EQ(expected.size(), variables.size() * n_out);
    ASSERT_EQ(got.size(), paired->directions.size() * n_out);
    for (size_t j = 0; j < paired->directions.size(); ++j) {
        const auto [k1, k2] = paired->directions[j];
        for (size_t o = 0; o < n_out; ++o) {
            const Pair g = got[j * n_out + o];
            EXPECT_NEAR(g.first, expected[static_cast<size_t>(k1) * n_out + o].first, 1e-12) << j << " " << o;
            if (k2 >= 0) {
                EXPECT_NEAR(g.second, expected[static_cast<size_t>(k2) * n_out + o].first, 1e-12) << j << " " << o;
            }
        }
    }
    // And the derivatives along q3 are 0.
    for (size_t o = 0; o < n_out; ++o) EXPECT_EQ(expected[2 * n_out + o].first, 0.0);
}

TEST(PairedDerivative, TheDirectionsThatShareTheMostArePaired) {
    // a and b reach the whole chain, c only its end, d only a side branch.
    const symbol a("a"), b("b"), c("c"), d("d"), t0("t0"), t1("t1"), t2("t2"), t3("t3");
    Program p;
    p.temps = {t0, t1, t2, t3};
    p.definitions = {a * b, GiNaC::sin(t0), t1 * c, d * d};
    p.outputs = {t2, t3};
    const ForwardTangents tangents = forward_tangents(p, {a, b, c, d}, "_t");
    const std::vector<std::pair<int, int>> pairs = pairing(tangents);
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0], std::make_pair(0, 1));  // a with b
    EXPECT_EQ(pairs[1], std::make_pair(2, 3));  // what is left
}

TEST(PairedDerivative, ATangentThatIsNotLinearInTheTangentsIsNotPaired) {
    // A hand-made "tangent" that multiplies two tangents: pair_tangents declines.
    const symbol x("x"), t0("t0"), t1("t1"), d0("d0"), d1("d1");
    Program p;
    p.temps = {t0, t1};
    p.definitions = {x * x, t0 * x};
    p.outputs = {t1};
    ForwardTangents tangents;
    ForwardTangents::Direction direction;
    direction.tangent = {std::make_pair(d0, ex(2 * x)), std::make_pair(d1, ex(d0 * d0))};
    direction.outputs = {d1};
    tangents.directions = {direction, direction};
    EXPECT_FALSE(pair_tangents(p, {x, x}, tangents, "_p").has_value());
}

}  // namespace
}  // namespace eomgen
