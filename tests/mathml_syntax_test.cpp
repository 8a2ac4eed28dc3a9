// The MathML printer (emitters/mathml_syntax.hpp): the markup of random and
// shipped-model expressions is read back by an independent little MathML
// evaluator (tests/support/mathml_evaluator.hpp) and must
// give the expression's value at random points; well-formedness (every element
// closed); names as letters with subscripts and dots.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/lagrange.hpp"
#include "emitters/mathml_syntax.hpp"
#include "model/model_loader.hpp"
#include "support/mathml_evaluator.hpp"
#include "support/test_paths.hpp"

using namespace eomgen;

namespace {

// Symbols print as their plain names, so that the evaluator can look them up.
std::string plain(const GiNaC::symbol& s) { return "<mi>" + s.get_name() + "</mi>"; }

// The evaluator's values by the identifiers' markup.
std::map<std::string, double> by_markup(const std::map<std::string, double>& values) {
    std::map<std::string, double> out;
    for (const auto& [name, v] : values) out["<mi>" + name + "</mi>"] = v;
    return out;
}

double mathml_value(const std::string& markup, const std::map<std::string, double>& values) {
    return eomgen::test::mathml_value(markup, by_markup(values));
}

}  // namespace

TEST(MathmlSyntax, RandomExpressionsReadBackToTheirValues) {
    const GiNaC::symbol a("a"), b("b"), c("c");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.3, 2.0);
    const std::vector<GiNaC::ex> atoms = {a, b, c, 2, GiNaC::numeric(3, 7), GiNaC::numeric(-5, 2), 0.0436271234, GiNaC::Pi};
    std::uniform_int_distribution<int> pick_atom(0, static_cast<int>(atoms.size()) - 1), pick_op(0, 7);
    std::function<GiNaC::ex(int)> random_ex = [&](int depth) -> GiNaC::ex {
        if (depth == 0) return atoms[static_cast<size_t>(pick_atom(rng))];
        const GiNaC::ex x = random_ex(depth - 1), y = random_ex(depth - 1);
        switch (pick_op(rng)) {
            case 0: return x + y;
            case 1: return x - y;
            case 2: return x * y;
            case 3: return x / (y * y + 1);
            case 4: return GiNaC::pow(x, 2) - y;
            case 5: return GiNaC::sqrt(x * x + 1) * y;
            case 6: return GiNaC::sin(x) + GiNaC::cos(a + y);
            default: return -x * GiNaC::pow(b, -3) + y;
        }
    };
    CanonicalOrder order;
    MathmlSyntax mathml(order, plain);
    for (int trial = 0; trial < 300; ++trial) {
        const GiNaC::ex e = random_ex(1 + trial % 4);
        const std::map<std::string, double> values = {{"a", u(rng)}, {"b", u(rng)}, {"c", u(rng)}};
        const double expected = GiNaC::ex_to<GiNaC::numeric>(
                                    GiNaC::evalf(e.subs(GiNaC::lst{a == values.at("a"), b == values.at("b"),
                                                                   c == values.at("c")})))
                                    .to_double();
        const std::string markup = mathml(e);
        double got = NAN;
        ASSERT_NO_THROW(got = mathml_value(markup, values)) << e << "\n" << markup;
        EXPECT_NEAR(got, expected, 1e-9 * (1 + std::abs(expected))) << e << "\n" << markup;
    }
}

TEST(MathmlSyntax, ShippedModelMassMatrixReadsBack) {
    const Model model = load_model(test::model_path("two_link_planar.yaml"));
    const Dynamics d = derive_lagrange(model);
    CanonicalOrder order;
    MathmlSyntax mathml(order, plain);
    std::map<std::string, double> values;
    GiNaC::exmap subs;
    double x = 0.37;
    for (const auto& p : model.parameters) {
        values[p.name] = x += 0.61;
        subs[p.symbol] = values[p.name];
    }
    for (const auto& q : model.q()) {
        values[q.get_name()] = x += 0.29;
        subs[q] = values[q.get_name()];
    }
    for (const auto& row : d.M)
        for (const auto& e : row) {
            const double expected = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(subs))).to_double();
            EXPECT_NEAR(mathml_value(mathml(e), values), expected, 1e-12 * (1 + std::abs(expected))) << e;
        }
}

TEST(MathmlSyntax, IdentifiersAreLettersWithSubscriptsAndDots) {
    EXPECT_EQ(mathml_identifier("theta1"), "<msub><mi>&#x3B8;</mi><mn>1</mn></msub>");
    EXPECT_EQ(mathml_identifier("theta1_dot"),
              "<msub><mover accent=\"true\"><mi>&#x3B8;</mi><mo>&#x2D9;</mo></mover><mn>1</mn></msub>");
    EXPECT_EQ(mathml_identifier("x_ddot"), "<mover accent=\"true\"><mi>x</mi><mo>&#xA8;</mo></mover>");
    EXPECT_EQ(mathml_identifier("m_c"), "<msub><mi>m</mi><mi>c</mi></msub>");
    EXPECT_EQ(mathml_identifier("L12"), "<msub><mi>L</mi><mn>12</mn></msub>");
    EXPECT_EQ(mathml_identifier("Omega"), "<mi>&#x3A9;</mi>");
    EXPECT_EQ(mathml_identifier("len"), "<mi mathvariant=\"normal\">len</mi>");
    EXPECT_EQ(xml_escape("a<b&\"c\""), "a&lt;b&amp;&quot;c&quot;");
}
