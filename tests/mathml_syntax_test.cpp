// The MathML printer (emitters/mathml_syntax.hpp): the markup of random and
// shipped-model expressions is read back by an independent little MathML
// evaluator below (mrow, mi, mn, mo, mfrac, msqrt, msup, msub, mover) and must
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
#include "support/test_paths.hpp"

using namespace eomgen;

namespace {

struct Node {
    std::string tag, text;
    std::vector<std::unique_ptr<Node>> children;
};

// A minimal XML reader: elements with attributes (ignored) and text.
class Reader {
public:
    explicit Reader(const std::string& s) : s_(s) {}
    std::vector<std::unique_ptr<Node>> nodes(const std::string& closing) {
        std::vector<std::unique_ptr<Node>> out;
        while (true) {
            if (at_ >= s_.size()) {
                if (!closing.empty()) throw std::runtime_error("unclosed <" + closing + ">");
                return out;
            }
            if (s_.compare(at_, 2, "</") == 0) {
                const size_t end = s_.find('>', at_);
                const std::string tag = s_.substr(at_ + 2, end - at_ - 2);
                if (tag != closing) throw std::runtime_error("</" + tag + "> closes <" + closing + ">");
                at_ = end + 1;
                return out;
            }
            if (s_[at_] != '<') throw std::runtime_error("text outside a token element at " + std::to_string(at_));
            const size_t end = s_.find('>', at_);
            std::string head = s_.substr(at_ + 1, end - at_ - 1);
            at_ = end + 1;
            auto n = std::make_unique<Node>();
            n->tag = head.substr(0, head.find(' '));
            if (n->tag == "mi" || n->tag == "mn" || n->tag == "mo" || n->tag == "mtext") {
                const size_t close = s_.find("</" + n->tag + ">", at_);
                n->text = s_.substr(at_, close - at_);
                at_ = close + n->tag.size() + 3;
            } else {
                n->children = nodes(n->tag);
            }
            out.push_back(std::move(n));
        }
    }

private:
    const std::string& s_;
    size_t at_ = 0;
};

// Evaluates a sequence of MathML items: operators + - (binary and unary), the
// invisible times, function application; schemata by their meaning.
class Evaluator {
public:
    explicit Evaluator(std::map<std::string, double> values) : values_(std::move(values)) {}

    double row(const std::vector<std::unique_ptr<Node>>& items) {
        // Parentheses: (mo "(") row (mo ")").
        if (items.size() == 3 && items[0]->tag == "mo" && items[0]->text == "(") return element(*items[1]);
        size_t k = 0;
        double sum = 0;
        int sign = 1;
        if (k < items.size() && is_op(*items[k], "-")) {
            sign = -1;
            ++k;
        }
        while (k < items.size()) {
            double product = factor(items, k);
            while (k < items.size() && is_op(*items[k], "&#x2062;")) {
                ++k;
                product *= factor(items, k);
            }
            sum += sign * product;
            if (k < items.size()) {
                if (is_op(*items[k], "+")) sign = 1;
                else if (is_op(*items[k], "-")) sign = -1;
                else throw std::runtime_error("unexpected <" + items[k]->tag + ">" + items[k]->text);
                ++k;
            }
        }
        return sum;
    }

private:
    static bool is_op(const Node& n, const std::string& t) { return n.tag == "mo" && n.text == t; }

    double factor(const std::vector<std::unique_ptr<Node>>& items, size_t& k) {
        if (k + 1 < items.size() && items[k]->tag == "mi" && is_op(*items[k + 1], "&#x2061;")) {
            const std::string f = items[k]->text;
            k += 2;
            const double x = factor(items, k);
            if (f == "sin") return std::sin(x);
            if (f == "cos") return std::cos(x);
            if (f == "tan") return std::tan(x);
            if (f == "exp") return std::exp(x);
            throw std::runtime_error("function " + f);
        }
        return element(*items[k++]);
    }

    double element(const Node& n) {
        if (n.tag == "mn") return std::stod(n.text);
        if (n.tag == "mi") {
            if (n.text == "&#x3C0;") return M_PI;
            auto it = values_.find(n.text);
            if (it == values_.end()) throw std::runtime_error("unknown <mi>" + n.text);
            return it->second;
        }
        if (n.tag == "mrow") return row(n.children);
        if (n.tag == "mfrac") return element(*n.children.at(0)) / element(*n.children.at(1));
        if (n.tag == "msqrt") return std::sqrt(row(n.children));
        if (n.tag == "msup") return std::pow(element(*n.children.at(0)), element(*n.children.at(1)));
        throw std::runtime_error("element <" + n.tag + ">");
    }

    std::map<std::string, double> values_;
};

// Symbols print as their plain names, so that the evaluator can look them up.
std::string plain(const GiNaC::symbol& s) { return "<mi>" + s.get_name() + "</mi>"; }

double mathml_value(const std::string& markup, const std::map<std::string, double>& values) {
    Reader r(markup);
    const auto nodes = r.nodes("");
    return Evaluator(values).row(nodes);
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
