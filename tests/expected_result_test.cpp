// The expected-result files of eomgen check (dynamics/expected_result.hpp,
// docs/expected-file.md): entries paired with the derived results in file order,
// equal and differing entries told apart (symbolically, and numerically past the
// symbolic budget), and every kind of bad input rejected at FILE:LINE:COL with its
// message.
#include <gtest/gtest.h>

#include "dynamics/expected_result.hpp"
#include "dynamics/lagrange.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

struct Lecture1 {
    Model model = load_model(test::model_path("two_link_planar.yaml"));
    Dynamics d = derive_lagrange(model);
    GiNaC::ex symbol(const std::string& name) const { return model.symbols().at(name); }
};

const Lecture1& lecture1() {
    static const Lecture1 l;
    return l;
}

std::vector<ExpectedEntry> read(const std::string& text) {
    return read_expected_results(lecture1().model, lecture1().d, text, "expected.yaml");
}

// The message of the ModelError that reading `text` throws ("" when it throws none).
std::string error_of(const std::string& text) {
    try {
        read(text);
    } catch (const ModelError& e) {
        return e.what();
    }
    return "";
}

TEST(ExpectedResult, EntriesArePairedWithTheDerivedResultsInFileOrder) {
    const auto entries = read(
        "T: null\n"
        "G: [\"(m1/2 + m2)*g*L1*C1 + m2*g*L2*C12/2\", null]\n"
        "M:\n  - null\n  - [\"m2*(L1*L2*C2/2 + L2^2/3)\", \"m2*L2^2/3\"]\n"
        "V: \"0\"\n");
    ASSERT_EQ(entries.size(), 4u);
    EXPECT_EQ(entries[0].label, "G[1]");
    EXPECT_EQ(entries[1].label, "M[2][1]");
    EXPECT_EQ(entries[2].label, "M[2][2]");
    EXPECT_EQ(entries[3].label, "V");
    const Dynamics& d = lecture1().d;
    EXPECT_TRUE(entries[0].derived.is_equal(d.G[0]));
    EXPECT_TRUE(entries[1].derived.is_equal(d.M[1][0]));
    EXPECT_TRUE(entries[2].derived.is_equal(d.M[1][1]));
    EXPECT_TRUE(entries[3].derived.is_equal(d.V));
    // C2 and C12 are the abbreviations of cos(theta2) and cos(theta1 + theta2).
    const Lecture1& l = lecture1();
    EXPECT_TRUE((entries[1].expected - l.symbol("m2") * (l.symbol("L1") * l.symbol("L2") *
                                                             GiNaC::cos(l.symbol("theta2")) / 2 +
                                                         GiNaC::pow(l.symbol("L2"), 2) / 3))
                    .expand()
                    .is_zero());
    for (size_t i = 0; i < 3; ++i)
        EXPECT_EQ(check_expected_entry(l.model, entries[i]).outcome, EntryCheck::Outcome::Equal) << entries[i].label;
    // V is not 0: that entry differs by -V.
    const EntryCheck v = check_expected_entry(l.model, entries[3]);
    EXPECT_EQ(v.outcome, EntryCheck::Outcome::Differs);
    EXPECT_TRUE((v.difference + d.V).expand().is_zero()) << v.difference;
}

TEST(ExpectedResult, ADifferingEntryGivesExpectedMinusDerived) {
    const auto entries = read("M: [[\"(m1/2 + m2)*L1^2 + m2*L1*L2*C2 + m2*L2^2/3\", null], null]\n");
    ASSERT_EQ(entries.size(), 1u);
    const EntryCheck c = check_expected_entry(lecture1().model, entries[0]);
    EXPECT_EQ(c.outcome, EntryCheck::Outcome::Differs);
    EXPECT_FALSE(c.ok());
    const Lecture1& l = lecture1();
    EXPECT_TRUE((c.difference - l.symbol("m1") * GiNaC::pow(l.symbol("L1"), 2) / 6).expand().is_zero())
        << c.difference;
}

TEST(ExpectedResult, PastTheSymbolicBudgetTheComparisonIsNumeric) {
    // A product of two sums of 100 frequencies each is beyond trig-canonical form's budget.
    const Lecture1& l = lecture1();
    GiNaC::ex P = 0, Q = 0;
    for (int k = 1; k <= 100; ++k) {
        P += GiNaC::cos(k * l.symbol("theta1"));
        Q += GiNaC::cos(k * l.symbol("theta2"));
    }
    const GiNaC::ex one = GiNaC::pow(GiNaC::sin(l.symbol("theta1")), 2) + GiNaC::pow(GiNaC::cos(l.symbol("theta1")), 2);
    const EntryCheck same = check_expected_entry(l.model, {"H[1]", P * Q, P * Q * one, "H", 0, -1});
    EXPECT_EQ(same.outcome, EntryCheck::Outcome::NumericallyEqual);
    EXPECT_TRUE(same.ok());
    EXPECT_LE(same.largest_relative_difference, 1e-9);
    const EntryCheck off = check_expected_entry(l.model, {"H[1]", P * Q + 1, P * Q * one, "H", 0, -1});
    EXPECT_EQ(off.outcome, EntryCheck::Outcome::NumericallyDiffers);
    EXPECT_FALSE(off.ok());
    EXPECT_GT(off.largest_relative_difference, 1e-5);
}

// Floating-point data (a CAD angle through a rotation): round-off is forgiven, a
// wrong term is not, however its decimals are typed. The tolerance is relative to the
// coefficients' values: a decimal typed as 5.481523181952036 is the fraction
// 5481523181952036 / 10^15, whose numerator alone once made the scale 5e15 and let an
// added 1000 pass.
TEST(ExpectedResult, WithFloatingPointDataAWrongTermDiffersHoweverItIsTyped) {
    const Model m = parse_model(
        "name: pendulum_cad\n"
        "gravity: [0, 0, -9.81]\n"
        "links:\n"
        "  - name: link1\n"
        "    joint: {name: q1, type: revolute, axis: [1, 0, 0]}\n"
        "    origin: {xyz: [0, 0, 0], rpy: [0, 0.9778957, 0]}\n"
        "    mass: 2\n"
        "    com: [0, 0.5, 0]\n"
        "    inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1}\n",
        "pendulum_cad.yaml");
    const Dynamics d = derive_lagrange(m);
    // G1 = m g r cos(pitch) cos(q1) with g r m = 9.81: 5.481523181952036... C1.
    const auto outcome = [&](const std::string& g) {
        const auto entries = read_expected_results(m, d, "G: [\"" + g + "\"]\n", "expected.yaml");
        return check_expected_entry(m, entries.at(0)).outcome;
    };
    using O = EntryCheck::Outcome;
    EXPECT_EQ(outcome("5.481523181952036*C1"), O::Equal);
    EXPECT_EQ(outcome("5.4815231819520*C1"), O::Equal);  // 1e-14 off: round-off
    for (const char* wrong : {"5.481523181952036*C1 + 1000", "5.481523181952036*C1 + 1e-3", "5.481523181952036*C1 + q1",
                              "5.481523181952036*C1 + S1", "2*5.481523181952036*C1", "5.4815*C1", "6*C1"})
        EXPECT_EQ(outcome(wrong), O::Differs) << wrong;
}

TEST(ExpectedResult, BadInputIsRejectedAtItsLocation) {
    EXPECT_EQ(error_of("- \"1\"\n"), "expected.yaml:1:1: error: expected a mapping with keys M, C, H, G, D, tau, T, V");
    EXPECT_EQ(error_of("T: \"0\"\nK: \"0\"\n"),
              "expected.yaml:2:1: error: unknown key 'K' (expected M, C, H, G, D, tau, T or V)");
    EXPECT_EQ(error_of("G: [\"0\"]\n"),
              "expected.yaml:1:4: error: G must be a list of 2 entries (two_link_planar has 2 coordinates)");
    EXPECT_EQ(error_of("M: [[\"0\", \"0\"], [\"0\"]]\n"),
              "expected.yaml:1:17: error: M[2] must be a list of 2 entries (two_link_planar has 2 coordinates)");
    EXPECT_EQ(error_of("tau: \"0\"\n"),
              "expected.yaml:1:6: error: tau must be a list of 2 entries (two_link_planar has 2 coordinates)");
    EXPECT_EQ(error_of("T: [\"0\"]\n"), "expected.yaml:1:4: error: T must be an expression (a string)");
    EXPECT_EQ(error_of("H: [\"0\", [\"0\"]]\n"), "expected.yaml:1:10: error: H[2] must be an expression (a string)");
    EXPECT_EQ(error_of("T: \"m3*theta1_dot^2\"\n"),
              "expected.yaml:1:4: error: unknown name 'm3' in 'm3*theta1_dot^2' (declare it under parameters)");
    EXPECT_EQ(error_of("V: \"C11\"\n"),
              "expected.yaml:1:4: error: unknown name 'C11' in 'C11' (declare it under parameters)");
    const std::string syntax = error_of("M: [[\"1\", \"2\"]\n");
    EXPECT_EQ(syntax.rfind("expected.yaml:", 0), 0u) << syntax;
    EXPECT_NE(syntax.find(": error: YAML syntax: "), std::string::npos) << syntax;
    EXPECT_EQ(error_of("T: \"0\"\n"), "");
}

TEST(ExpectedResult, TheFileIsReadOrItsAbsenceReported) {
    const std::string path = test::model_path("two_link_planar.expected.yaml");
    EXPECT_EQ(read_expected_file(path), test::read_file(path));
    EXPECT_EQ(read(read_expected_file(path)).size(), 12u);
    try {
        read_expected_file("/nonexistent/expected.yaml");
        ADD_FAILURE() << "no error for a missing file";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/expected.yaml: error: cannot open the expected-result file: No such file or directory");
    }
}

}  // namespace
}  // namespace eomgen
