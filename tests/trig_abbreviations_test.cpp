// The lecture's trig abbreviations read back into sin/cos (model/trig_abbreviations.hpp):
// which names become abbreviations, which are left to parse_expression's
// "unknown name", and the rules for coordinates without a single trailing digit.
#include <gtest/gtest.h>

#include "model/expression.hpp"
#include "model/trig_abbreviations.hpp"

namespace eomgen {
namespace {

// A chain of revolute joints named `names` (parameters p and C1 available).
Model chain(const std::vector<std::string>& names) {
    std::string yaml = "name: chain\nparameters:\n  p: {value: 1}\n  C1: {value: 2}\nlinks:\n";
    for (const auto& n : names)
        yaml += "  - name: link_" + n + "\n    joint: {name: " + n +
                ", type: revolute, axis: [0, 0, 1]}\n    origin: {xyz: [1, 0, 0]}\n    mass: 1\n";
    return parse_model(yaml, "chain.yaml");
}

GiNaC::symtab abbreviations_of(const Model& model, const std::string& text) {
    GiNaC::symtab table = model.symbols();
    add_trig_abbreviations(model, text, table);
    return table;
}

GiNaC::ex coordinate(const Model& m, int i) { return m.coordinate(i).q; }

// parse_expression's message for `text` over `table`, or "" when it parses.
std::string parse_error(const std::string& text, const GiNaC::symtab& table) {
    try {
        parse_expression(text, table, SourceLocation{"expected.yaml", 3, 5});
    } catch (const ModelError& e) {
        return e.what();
    }
    return "";
}

TEST(TrigAbbreviations, SinesAndCosinesOfSumsOfCoordinates) {
    const Model m = chain({"theta1", "theta2", "theta3"});
    const GiNaC::symtab t = abbreviations_of(m, "m*S1*C12 + S123^2 - C3*S21");
    ASSERT_TRUE(t.count("S1"));
    EXPECT_TRUE(t.at("S1").is_equal(GiNaC::sin(coordinate(m, 0))));
    EXPECT_TRUE(t.at("C12").is_equal(GiNaC::cos(coordinate(m, 0) + coordinate(m, 1))));
    EXPECT_TRUE(t.at("S123").is_equal(GiNaC::sin(coordinate(m, 0) + coordinate(m, 1) + coordinate(m, 2))));
    EXPECT_TRUE(t.at("C3").is_equal(GiNaC::cos(coordinate(m, 2))));
    EXPECT_TRUE(t.at("S21").is_equal(GiNaC::sin(coordinate(m, 0) + coordinate(m, 1))));
    // Only the abbreviations the text uses.
    EXPECT_FALSE(t.count("S2"));
    EXPECT_FALSE(t.count("C123"));
    const GiNaC::ex e = parse_expression("S1*C12", t, SourceLocation{"expected.yaml", 1, 1});
    EXPECT_TRUE((e - GiNaC::sin(coordinate(m, 0)) * GiNaC::cos(coordinate(m, 0) + coordinate(m, 1))).is_zero());
}

TEST(TrigAbbreviations, NamesThatAreNoAbbreviationAreUnknown) {
    const Model m = chain({"theta1", "theta2"});
    // A repeated digit, a digit without a coordinate, not a whole word, lower case.
    const std::string text = "C11 + S3 + C1x + xS1 + s1 + C12_dot";
    const GiNaC::symtab t = abbreviations_of(m, text);
    for (const char* name : {"C11", "S3", "C1x", "xS1", "s1", "C12_dot"}) EXPECT_FALSE(t.count(name)) << name;
    EXPECT_EQ(parse_error("C11", t),
              "expected.yaml:3:5: error: unknown name 'C11' in 'C11' (declare it under parameters)");
    EXPECT_EQ(parse_error("2*S3", t),
              "expected.yaml:3:5: error: unknown name 'S3' in '2*S3' (declare it under parameters)");
}

TEST(TrigAbbreviations, AParameterOfTheSameNameTakesPrecedence) {
    const Model m = chain({"theta1", "theta2"});
    const GiNaC::symtab t = abbreviations_of(m, "C1*S1");
    ASSERT_NE(m.find_parameter("C1"), nullptr);
    EXPECT_TRUE(t.at("C1").is_equal(m.find_parameter("C1")->symbol));
    EXPECT_TRUE(t.at("S1").is_equal(GiNaC::sin(coordinate(m, 0))));
}

TEST(TrigAbbreviations, OnlyCoordinatesWithOneTrailingDigit) {
    // x and q10 have no abbreviation; q2 has S2.
    const Model m = chain({"x", "q10", "q2"});
    const GiNaC::symtab t = abbreviations_of(m, "S0 + S1 + C10 + S2");
    EXPECT_FALSE(t.count("S0"));
    EXPECT_FALSE(t.count("S1"));
    EXPECT_FALSE(t.count("C10"));
    ASSERT_TRUE(t.count("S2"));
    EXPECT_TRUE(t.at("S2").is_equal(GiNaC::sin(coordinate(m, 2))));
    EXPECT_EQ(parse_error("C10", t),
              "expected.yaml:3:5: error: unknown name 'C10' in 'C10' (declare it under parameters)");
}

TEST(TrigAbbreviations, TheLaterOfTwoCoordinatesEndingInTheSameDigitCounts) {
    const Model n = chain({"q3", "theta3"});
    const GiNaC::symtab u = abbreviations_of(n, "S3");
    ASSERT_TRUE(u.count("S3"));
    EXPECT_TRUE(u.at("S3").is_equal(GiNaC::sin(coordinate(n, 1))));
    EXPECT_FALSE(u.at("S3").is_equal(GiNaC::sin(coordinate(n, 0))));
}

TEST(TrigAbbreviations, WithoutDigitsInTheNamesDigitsNumberTheCoordinates) {
    // x, theta (cart-pole): S2 = sin(theta), C12 = cos(x + theta).
    const Model m = chain({"x", "theta"});
    const GiNaC::symtab t = abbreviations_of(m, "S2 + C12 + S3");
    ASSERT_TRUE(t.count("S2"));
    EXPECT_TRUE(t.at("S2").is_equal(GiNaC::sin(coordinate(m, 1))));
    EXPECT_TRUE(t.at("C12").is_equal(GiNaC::cos(coordinate(m, 0) + coordinate(m, 1))));
    EXPECT_FALSE(t.count("S3"));  // no third coordinate
}

TEST(TrigAbbreviations, NamedFormForAnyCoordinateNames) {
    const Model m = chain({"phi", "theta", "left_elbow", "left"});
    const GiNaC::symtab t = abbreviations_of(m, "S_phi*C_phi_theta + S_left_elbow + C_left + S_theta_left_elbow_phi"
                                                " + S_psi + C_phi_phi + S_phi_ + C_");
    ASSERT_TRUE(t.count("S_phi"));
    EXPECT_TRUE(t.at("S_phi").is_equal(GiNaC::sin(coordinate(m, 0))));
    EXPECT_TRUE(t.at("C_phi_theta").is_equal(GiNaC::cos(coordinate(m, 0) + coordinate(m, 1))));
    EXPECT_TRUE(t.at("S_left_elbow").is_equal(GiNaC::sin(coordinate(m, 2))));
    EXPECT_TRUE(t.at("C_left").is_equal(GiNaC::cos(coordinate(m, 3))));
    EXPECT_TRUE(t.at("S_theta_left_elbow_phi")
                    .is_equal(GiNaC::sin(coordinate(m, 0) + coordinate(m, 1) + coordinate(m, 2))));
    // No such coordinate, a repeated one, a trailing or missing name: unknown names.
    for (const char* name : {"S_psi", "C_phi_phi", "S_phi_", "C_"}) EXPECT_FALSE(t.count(name)) << name;
    EXPECT_EQ(parse_error("S_psi", t),
              "expected.yaml:3:5: error: unknown name 'S_psi' in 'S_psi' (declare it under parameters)");
    // With digits in the names, the named form works as well.
    const Model d = chain({"theta1", "theta2"});
    const GiNaC::symtab u = abbreviations_of(d, "C_theta1_theta2");
    EXPECT_TRUE(u.at("C_theta1_theta2").is_equal(GiNaC::cos(coordinate(d, 0) + coordinate(d, 1))));
}

}  // namespace
}  // namespace eomgen
