// The presentation form of spatial mechanisms (simplification/trig_products.hpp,
// kinematics/parallel_axes.hpp): products of sines and cosines as textbooks print
// them, sums of angles only about parallel axes, and planar chains left in the
// lecture's C12 form.
//
// The textbook models (tests/textbook/*.yaml) print their closed forms as typed
// from the books: the strings of the summary are compared, and `eomgen check`
// compares the typed expected files by value.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/parallel_axes.hpp"
#include "model/model.hpp"
#include "simplification/trig_products.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using GiNaC::ex;

std::string textbook(const std::string& file) { return test::source_dir() + "/tests/textbook/" + file; }

// The summary line that starts with `key` (e.g. "M11 = "), without its key.
std::string summary_line(const std::string& summary, const std::string& key) {
    const size_t at = summary.find("\n" + key);
    if (at == std::string::npos) return "<no line " + key + ">";
    const size_t start = at + 1 + key.size();
    return summary.substr(start, summary.find('\n', start) - start);
}

std::string summary_of(const std::string& model) {
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + model + "'", false);
    EXPECT_EQ(r.status, 0) << r.output;
    return r.output;
}

double value(const ex& e, const GiNaC::exmap& at) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double(); }

TEST(ParallelAxes, PlanarChainIsOneGroupAndAnElbowArmTwo) {
    const Model planar = load_model(test::model_path("two_link_planar.yaml"));
    const ParallelAxes p = parallel_axes(planar);
    EXPECT_EQ(p.groups(), 1);
    EXPECT_EQ(p.parallel_parent, (std::vector<int>{-1, 0}));
    const Model elbow = load_model(textbook("elbow_arm.yaml"));
    const ParallelAxes e = parallel_axes(elbow);
    EXPECT_EQ(e.groups(), 2);
    EXPECT_EQ(e.parallel_parent, (std::vector<int>{-1, -1, 1}));  // shoulder and elbow parallel, the waist not
    const Model stanford = load_model(textbook("stanford_rrp.yaml"));
    const ParallelAxes s = parallel_axes(stanford);
    EXPECT_EQ(s.revolute, (std::vector<bool>{true, true, false}));
    EXPECT_EQ(s.groups(), 2);
}

TEST(ParallelAxes, AxesMadeParallelByATypedQuarterTurnCount) {
    // rpy with pi/2 typed as 1.5707963268 twice turns z into z again (up to the
    // typed digits): still parallel. One quarter turn about x is not.
    const Model m = parse_model(
        "name: m\nlinks:\n"
        "  - {name: a, joint: {name: q1, axis: [0, 0, 1]}, mass: 1}\n"
        "  - {name: b, joint: {name: q2, axis: [0, 1, 0]}, origin: {xyz: [0.3, 0, 0], rpy: [1.5707963268, 0, 0]}, mass: 1}\n"
        "  - {name: c, joint: {name: q3, axis: [1, 0, 0]}, origin: {xyz: [0.2, 0, 0], rpy: [0, 0, 1.5707963268]}, mass: 1}\n",
        "m.yaml");
    const ParallelAxes p = parallel_axes(m);
    // b's y axis after the roll is the parent's z: parallel; c's x after the yaw is b's y.
    EXPECT_EQ(p.parallel_parent, (std::vector<int>{-1, 0, 1}));
}

TEST(TrigProducts, ExpansionHasTheValueOfTheFourierForm) {
    // Atoms θ1 | θ2, θ2 + θ3 (θ3 parallel to θ2), θ4 prismatic.
    GiNaC::symbol q1("q1"), q2("q2"), q3("q3"), a("a"), b("b");
    AngleAtoms atoms{{q1, q2, q3}, {-1, -1, 1}, {true, true, true}};
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> k(-2, 2);
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<TrigTerm> terms{{a * b + 2, 1}};
        ex fourier = a * b + 2;
        for (int t = 0; t < 3; ++t) {
            const ex arg = k(rng) * q1 + k(rng) * q2 + k(rng) * q3;
            if (arg.is_zero()) continue;
            const ex basis = (t % 2 ? GiNaC::sin(arg) : GiNaC::cos(arg));
            const ex c = (t + 1) * a - GiNaC::numeric(t, 3) * b;
            terms.push_back({c, basis});
            fourier += c * basis;
        }
        const auto products = trig_products(terms, atoms, true);
        if (!products) continue;
        ex sum = 0;
        for (const auto& p : *products) {
            ex term = p.coefficient;
            for (const auto& [f, power] : p.factors) {
                ASSERT_TRUE(GiNaC::is_a<GiNaC::function>(f));
                // Only the atoms' own angles: θ1, θ2, θ2 + θ3.
                const ex arg = f.op(0);
                EXPECT_TRUE(arg.is_equal(q1) || arg.is_equal(q2) || arg.is_equal(q2 + q3)) << arg;
                term *= GiNaC::pow(f, power);
            }
            sum += term;
        }
        const GiNaC::exmap at{{q1, 0.31}, {q2, -1.27}, {q3, 2.03}, {a, 0.7}, {b, -1.9}};
        EXPECT_NEAR(value(sum, at), value(fourier, at), 1e-12) << fourier;
    }
}

TEST(TrigProducts, SquaresFoldToTheShorterSide) {
    GiNaC::symbol q1("q1"), q2("q2"), m("m");
    AngleAtoms atoms{{q1, q2}, {-1, -1}, {true, true}};
    // m/6 − m cos(2 q2)/6 = m S2²/3 (one term), and m/6 + m cos(2 q2)/6 = m C2²/3.
    for (int sign : {-1, 1}) {
        const auto p = trig_products({{m / 6, 1}, {sign * m / 6, GiNaC::cos(2 * q2)}}, atoms, true);
        ASSERT_TRUE(p);
        ASSERT_EQ(p->size(), 1u);
        EXPECT_TRUE((*p)[0].coefficient.is_equal(m / 3)) << (*p)[0].coefficient;
        ASSERT_EQ((*p)[0].factors.size(), 1u);
        EXPECT_TRUE((*p)[0].factors[0].first.is_equal(sign < 0 ? GiNaC::sin(q2) : GiNaC::cos(q2)));
        EXPECT_EQ((*p)[0].factors[0].second, 2);
    }
}

TEST(TrigProducts, PlanarFormKeptUnlessProductsAreShorter) {
    GiNaC::symbol q1("q1"), q2("q2"), m("m");
    AngleAtoms atoms{{q1, q2}, {-1, 0}, {true, true}};  // parallel: a planar chain
    // m cos(q2) stays C2 (products would be C1 C12 + S1 S12).
    EXPECT_FALSE(trig_products({{m, GiNaC::cos(q2)}}, atoms, false));
    // Not an integer combination of the coordinates: kept.
    EXPECT_FALSE(trig_products({{m, GiNaC::cos(q2 / 2)}}, atoms, true));
}

TEST(TrigProducts, ExamFurutaPendulumPrintsItsTextbookForm) {
    const std::string s = summary_of(textbook("furuta_pendulum.yaml"));
    EXPECT_EQ(summary_line(s, "M11 = "), "(m1/4 + m2)*L1^2 + J1 + m2*L2^2*S2^2/3");
    EXPECT_EQ(summary_line(s, "M12 = M21 = "), "-m2*L1*L2*C2/2");
    EXPECT_EQ(summary_line(s, "H1 = "), "2*m2*L2^2*S2*C2*theta1_dot*theta2_dot/3 + m2*L1*L2*S2*theta2_dot^2/2");
    EXPECT_EQ(summary_line(s, "H2 = "), "-m2*L2^2*S2*C2*theta1_dot^2/3");
    EXPECT_EQ(summary_line(s, "G2 = "), "-m2*L2*g*S2/2");
    EXPECT_EQ(s.find("cos(2"), std::string::npos) << s;
    EXPECT_EQ(s.find("sin(2"), std::string::npos) << s;
}

TEST(TrigProducts, ExamElbowArmPrintsItsTextbookForm) {
    const std::string s = summary_of(textbook("elbow_arm.yaml"));
    EXPECT_EQ(summary_line(s, "M11 = "), "I1 + m3*a2^2*C2^2 + m2*lc2^2*C2^2 + 2*m3*a2*lc3*C2*C23 + m3*lc3^2*C23^2");
    EXPECT_EQ(summary_line(s, "M22 = "), "m3*a2^2 + m2*lc2^2 + m3*lc3^2 + 2*m3*a2*lc3*C3");
    EXPECT_EQ(summary_line(s, "M23 = M32 = "), "m3*lc3^2 + m3*a2*lc3*C3");
    EXPECT_EQ(summary_line(s, "G2 = "), "m3*a2*g*C2 + m2*lc2*g*C2 + m3*lc3*g*C23");
    // θ3's own terms stay S3; no sum with the waist's angle anywhere.
    EXPECT_NE(summary_line(s, "H3 = ").find("m3*a2*lc3*S3*theta2_dot^2"), std::string::npos) << s;
    EXPECT_EQ(s.find("theta1 +"), std::string::npos) << s;
    EXPECT_EQ(s.find("C12"), std::string::npos) << s;
    EXPECT_EQ(s.find("(2*theta"), std::string::npos) << s;
}

TEST(TrigProducts, ExamStanfordArmPrintsItsTextbookForm) {
    const std::string s = summary_of(textbook("stanford_rrp.yaml"));
    EXPECT_EQ(summary_line(s, "M11 = "), "I1 + I2 + m3*d3^2*S2^2");
    EXPECT_EQ(summary_line(s, "H1 = "), "2*m3*d3^2*S2*C2*theta1_dot*theta2_dot + 2*m3*d3*S2^2*theta1_dot*d3_dot");
    EXPECT_EQ(summary_line(s, "H3 = "), "-m3*d3*S2^2*theta1_dot^2 - m3*d3*theta2_dot^2");
    EXPECT_EQ(summary_line(s, "G2 = "), "-m3*g*d3*S2");
}

TEST(TrigProducts, ExamTypedTextbookFormsCheckByValue) {
    for (const std::string m : {"furuta_pendulum", "elbow_arm", "stanford_rrp"}) {
        SCOPED_TRACE(m);
        const auto r = test::run_command(test::eomgen_binary() + " check '" + textbook(m + ".yaml") + "' '" +
                                         textbook(m + ".expected.yaml") + "'");
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find(", 0 differ"), std::string::npos) << r.output;
    }
}

TEST(TrigProducts, ExamPlanarLectureFormUnchanged) {
    const std::string s = summary_of(test::model_path("two_link_planar.yaml"));
    EXPECT_EQ(summary_line(s, "M11 = "), "(m1/3 + m2)*L1^2 + m2*L2^2/3 + m2*L1*L2*C2");
    EXPECT_EQ(summary_line(s, "G1 = ").find("C12") != std::string::npos, true) << s;
}

}  // namespace
}  // namespace eomgen
