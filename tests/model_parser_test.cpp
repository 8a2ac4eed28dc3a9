// The model file parser (docs/model-file.md): every malformed file in tests/malformed/ is
// rejected with the location and message its first line announces, and every model
// in models/ is accepted and read as intended.
//
// Test names all contain `model_parser` (for `ctest -R model_parser`).
//
// A malformed file's first line is `# expect: LINE:COL: SUBSTRING`: load_model must
// throw ModelError whose what() starts with `PATH:LINE:COL: error: ` and contains
// SUBSTRING.
//
// Warnings (inconsistent inertia when allowed, decimals almost multiples of pi/2)
// are tested at the end, in the library and through the eomgen program.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "model/right_angles.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace fs = std::filesystem;
using eomgen::Model;
using eomgen::ModelError;

namespace {

std::vector<std::string> files_in(const std::string& dir, const std::string& extension) {
    std::vector<std::string> files;
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().extension() == extension &&
                entry.path().string().find(".expected.") == std::string::npos)  // eomgen check files
                files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::string malformed_dir() { return eomgen::test::source_dir() + "/tests/malformed"; }
std::string models_dir() { return eomgen::test::source_dir() + "/models"; }

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

// Test names must be [A-Za-z0-9_].
std::string test_name(const std::string& path) {
    std::string n = stem(path);
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

Model parse(const std::string& text) { return eomgen::parse_model(text, "test.yaml"); }

// The gravity note that a small model without `gravity` gets (the parameter g added),
// tested by GravityDefaultsToMinusZWithGAdded.
bool is_gravity_note(const std::string& message) {
    return message.find("the model gives no 'gravity' and no parameter g") != std::string::npos;
}

// A model's warnings other than the gravity note.
std::vector<eomgen::ModelWarning> warnings_of(const Model& m) {
    std::vector<eomgen::ModelWarning> out;
    for (const auto& w : m.warnings)
        if (!is_gravity_note(w.message)) out.push_back(w);
    return out;
}

// Program stderr without the gravity note's line.
std::string without_gravity_note(const std::string& err) {
    std::istringstream in(err);
    std::string line, out;
    while (std::getline(in, line))
        if (!is_gravity_note(line)) out += line + "\n";
    return out;
}

bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().is_zero(); }

double value_of(const Model& m, const std::string& name) {
    const eomgen::Parameter* p = m.find_parameter(name);
    EXPECT_NE(p, nullptr) << name;
    if (!p) return 0;
    EXPECT_TRUE(p->value.has_value()) << name;
    return p->value.value_or(0);
}

std::vector<std::string> coordinate_names(const Model& m) {
    std::vector<std::string> names;
    for (int i = 0; i < m.dof(); ++i) names.push_back(m.coordinate(i).name);
    return names;
}

}  // namespace

// ---------------------------------------------------------------------------
// Malformed models.

class MalformedModel : public ::testing::TestWithParam<std::string> {};

TEST_P(MalformedModel, IsRejectedWithLocationAndMessage) {
    const std::string path = GetParam();
    const std::string text = eomgen::test::read_file(path);
    const std::string first_line = text.substr(0, text.find('\n'));
    std::smatch expect;
    static const std::regex pattern(R"(^# expect: (\d+):(\d+): (.+)$)");
    ASSERT_TRUE(std::regex_match(first_line, expect, pattern))
        << path << ": the first line must be '# expect: LINE:COL: SUBSTRING', not '" << first_line << "'";
    const std::string prefix = path + ":" + expect[1].str() + ":" + expect[2].str() + ": error: ";
    const std::string substring = expect[3].str();
    try {
        eomgen::load_model(path);
        FAIL() << path << ": accepted, expected an error containing '" << substring << "'";
    } catch (const ModelError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected the prefix '" << prefix << "'\n  got: " << what;
        EXPECT_NE(what.find(substring), std::string::npos)
            << "expected the message to contain '" << substring << "'\n  got: " << what;
        EXPECT_EQ(e.where().file, path);
        EXPECT_EQ(e.where().line, std::stoi(expect[1].str()));
        EXPECT_EQ(e.where().column, std::stoi(expect[2].str()));
    } catch (const std::exception& e) {
        FAIL() << path << ": threw something other than ModelError: " << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(ModelParser, MalformedModel, ::testing::ValuesIn(files_in(malformed_dir(), ".yaml")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

TEST(ModelParserCorpus, HasAtLeast35Files) { EXPECT_GE(files_in(malformed_dir(), ".yaml").size(), 35u); }

TEST(ModelParserValues, MissingFileIsAModelError) {
    const std::string path = malformed_dir() + "/does_not_exist.yaml";
    try {
        eomgen::load_model(path);
        FAIL() << "a missing file was accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": error: ", 0), 0u) << e.what();
    }
}

TEST(ModelParserValues, ParseModelNamesTheFileInMessages) {
    try {
        eomgen::parse_model("name: x\nlinks: []\n", "some/file.yaml");
        FAIL() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()), "some/file.yaml:2:8: error: links must be a non-empty list");
        EXPECT_EQ(e.message(), "links must be a non-empty list");
    }
}

// ---------------------------------------------------------------------------
// The example models.

class ExampleModel : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleModel, Parses) {
    const std::string path = GetParam();
    Model m;
    ASSERT_NO_THROW(m = eomgen::load_model(path)) << path;
    EXPECT_EQ(m.name, stem(path));
    EXPECT_GT(m.dof(), 0);
    EXPECT_EQ(m.source, path);
    // Every parameter has a default, so that numbers can be computed from every model.
    for (const auto& p : m.parameters) EXPECT_TRUE(p.value.has_value()) << path << ": " << p.name;
    // The file documents itself: its first line is a comment.
    EXPECT_EQ(eomgen::test::read_file(path).rfind("# ", 0), 0u) << path << " has no header comment";
    // Only PUMA 560 (published inertias kept as published) has warnings.
    if (stem(path) != "puma560")
        for (const auto& w : warnings_of(m)) ADD_FAILURE() << w.text();
}

INSTANTIATE_TEST_SUITE_P(ModelParser, ExampleModel, ::testing::ValuesIn(files_in(models_dir(), ".yaml")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

TEST(ModelParserModels, AllExpectedFilesExist) {
    for (const char* f : {"two_link_planar", "two_link_general", "cart_spring_pendulum", "three_link_planar",
                          "scara", "puma560"})
        EXPECT_TRUE(fs::exists(eomgen::test::model_path(std::string(f) + ".yaml"))) << f;
}

TEST(ModelParserModels, BuiltinEqualsTwoLinkPlanarFile) {
    EXPECT_EQ(eomgen::builtin_model_yaml(), eomgen::test::read_file(eomgen::test::model_path("two_link_planar.yaml")));
    const Model m = eomgen::builtin_model();
    EXPECT_EQ(m.name, "two_link_planar");
    EXPECT_EQ(m.source, "<built-in>");
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2"}));
    EXPECT_TRUE(warnings_of(m).empty());
}

TEST(ModelParserModels, TwoLinkPlanar) {
    const Model m = eomgen::load_model(eomgen::test::model_path("two_link_planar.yaml"));
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2"}));
    EXPECT_EQ(m.coordinate(0).qd.get_name(), "theta1_dot");
    EXPECT_EQ(m.coordinate(1).qdd.get_name(), "theta2_ddot");
    EXPECT_DOUBLE_EQ(value_of(m, "m1"), 1.0);
    EXPECT_DOUBLE_EQ(value_of(m, "L2"), 1.0);
    EXPECT_DOUBLE_EQ(value_of(m, "g"), 9.81);
    EXPECT_EQ(m.find_parameter("L1")->latex, "L_1");
    EXPECT_EQ(m.find_parameter("L1")->doc, "length of link 1");
    const GiNaC::ex g = m.find_parameter("g")->symbol;
    EXPECT_TRUE(same(m.gravity[0], 0));
    EXPECT_TRUE(same(m.gravity[1], -g));
    EXPECT_TRUE(same(m.gravity[2], 0));
    EXPECT_EQ(m.links[0].parent, -1);
    EXPECT_EQ(m.links[1].parent, 0);
    const GiNaC::ex L1 = m.find_parameter("L1")->symbol, m1 = m.find_parameter("m1")->symbol;
    EXPECT_TRUE(same(m.links[1].pre.p[0], L1));
    EXPECT_TRUE(same(m.links[0].com[0], L1 / 2));
    EXPECT_TRUE(same(m.links[0].mass, m1));
    EXPECT_TRUE(same(m.links[0].inertia[2][2], m1 * L1 * L1 / 12));
    EXPECT_TRUE(m.links[0].has_inertia);
}

TEST(ModelParserModels, TwoLinkGeneral) {
    const Model m = eomgen::load_model(eomgen::test::model_path("two_link_general.yaml"));
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2"}));
    for (const char* p : {"m1", "m2", "l1", "lc1", "lc2", "I1", "I2", "g"})
        EXPECT_NE(m.find_parameter(p), nullptr) << p;
    EXPECT_DOUBLE_EQ(value_of(m, "lc1"), 0.5);
    EXPECT_TRUE(same(m.find_parameter("I1")->exact_value, GiNaC::numeric(1, 12)));
    const GiNaC::ex I2 = m.find_parameter("I2")->symbol, l1 = m.find_parameter("l1")->symbol;
    EXPECT_TRUE(same(m.links[1].inertia[2][2], I2));
    EXPECT_TRUE(same(m.links[1].pre.p[0], l1));
    EXPECT_TRUE(same(m.links[1].com[0], m.find_parameter("lc2")->symbol));
}

TEST(ModelParserModels, CartSpringPendulum) {
    const Model m = eomgen::load_model(eomgen::test::model_path("cart_spring_pendulum.yaml"));
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"x", "theta"}));
    EXPECT_EQ(m.coordinate(0).type, eomgen::JointType::Prismatic);
    EXPECT_EQ(m.coordinate(1).type, eomgen::JointType::Revolute);
    EXPECT_TRUE(same(m.coordinate(0).axis[0], 1));
    ASSERT_TRUE(m.coordinate(0).spring_stiffness.has_value());
    EXPECT_TRUE(same(*m.coordinate(0).spring_stiffness, m.find_parameter("k")->symbol));
    EXPECT_TRUE(same(m.coordinate(0).spring_rest, 0));
    EXPECT_TRUE(same(m.links[0].mass, 0));
    EXPECT_FALSE(m.links[1].has_inertia);  // a point mass
    EXPECT_TRUE(same(m.links[1].com[1], -m.find_parameter("l")->symbol));
    for (const char* p : {"m", "l", "k", "g"}) EXPECT_NE(m.find_parameter(p), nullptr) << p;
}

TEST(ModelParserModels, ThreeLinkPlanar) {
    const Model m = eomgen::load_model(eomgen::test::model_path("three_link_planar.yaml"));
    ASSERT_EQ(m.dof(), 3);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2", "theta3"}));
    EXPECT_DOUBLE_EQ(value_of(m, "m3"), 1.0);
    EXPECT_DOUBLE_EQ(value_of(m, "L3"), 1.0);
    EXPECT_EQ(m.links[2].parent, 1);
}

TEST(ModelParserModels, Scara) {
    const Model m = eomgen::load_model(eomgen::test::model_path("scara.yaml"));
    ASSERT_EQ(m.dof(), 4);
    using eomgen::JointType;
    EXPECT_EQ(m.coordinate(0).type, JointType::Revolute);
    EXPECT_EQ(m.coordinate(1).type, JointType::Revolute);
    EXPECT_EQ(m.coordinate(2).type, JointType::Prismatic);
    EXPECT_EQ(m.coordinate(3).type, JointType::Revolute);
    for (int i = 0; i < 4; ++i) {
        // Every joint moves along or about the vertical.
        EXPECT_TRUE(same(m.coordinate(i).axis[0], 0)) << i;
        EXPECT_TRUE(same(m.coordinate(i).axis[1], 0)) << i;
        EXPECT_TRUE(same(GiNaC::abs(m.coordinate(i).axis[2]), 1)) << i;
        EXPECT_TRUE(m.links[i].has_inertia) << i;
    }
    const GiNaC::ex g = m.find_parameter("g")->symbol;
    EXPECT_TRUE(same(m.gravity[2], -g));
}

TEST(ModelParserModels, Puma560IsDenavitHartenbergWithSymbolicParameters) {
    const Model m = eomgen::load_model(eomgen::test::model_path("puma560.yaml"));
    ASSERT_EQ(m.dof(), 6);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"q1", "q2", "q3", "q4", "q5", "q6"}));
    for (const auto& link : m.links) EXPECT_EQ(link.placement, eomgen::PlacementKind::DH) << link.name;
    EXPECT_DOUBLE_EQ(value_of(m, "a2"), 0.4318);
    EXPECT_DOUBLE_EQ(value_of(m, "a3"), 0.0203);
    EXPECT_DOUBLE_EQ(value_of(m, "d3"), 0.15005);
    EXPECT_DOUBLE_EQ(value_of(m, "d4"), 0.4318);
    EXPECT_TRUE(same(m.find_parameter("d3")->exact_value, GiNaC::numeric(15005, 100000)));
    EXPECT_DOUBLE_EQ(value_of(m, "m2"), 17.4);
    EXPECT_DOUBLE_EQ(value_of(m, "rx2"), -0.3638);
    EXPECT_DOUBLE_EQ(value_of(m, "rz2"), 0.2275);
    EXPECT_DOUBLE_EQ(value_of(m, "Izz2"), 0.539);
    // Corke's published inertias, exactly (links 1 and 3 break the triangle inequality).
    EXPECT_DOUBLE_EQ(value_of(m, "Ixx1"), 0);
    EXPECT_DOUBLE_EQ(value_of(m, "Iyy1"), 0.35);
    EXPECT_DOUBLE_EQ(value_of(m, "Izz1"), 0);
    EXPECT_DOUBLE_EQ(value_of(m, "Ixx3"), 0.066);
    EXPECT_DOUBLE_EQ(value_of(m, "Iyy3"), 0.086);
    EXPECT_DOUBLE_EQ(value_of(m, "Izz3"), 0.0125);
    EXPECT_DOUBLE_EQ(value_of(m, "Izz6"), 0.04e-3);
    EXPECT_DOUBLE_EQ(value_of(m, "rz6"), 0.032);
    // Every inertial quantity is a parameter, so the equations stay symbolic.
    for (int i = 1; i <= 6; ++i) {
        const std::string n = std::to_string(i);
        for (const std::string p : {"m", "rx", "ry", "rz", "Ixx", "Iyy", "Izz"})
            EXPECT_NE(m.find_parameter(p + n), nullptr) << p + n;
        const auto& link = m.links[i - 1];
        EXPECT_TRUE(same(link.mass, m.find_parameter("m" + n)->symbol));
        EXPECT_TRUE(same(link.com[0], m.find_parameter("rx" + n)->symbol));
        EXPECT_TRUE(same(link.inertia[1][1], m.find_parameter("Iyy" + n)->symbol));
    }
    const GiNaC::ex g = m.find_parameter("g")->symbol;
    EXPECT_TRUE(same(m.gravity[2], -g));
}

TEST(ModelParserModels, Puma560WarnsAboutThePublishedInertiasOfLinks1And3) {
    const std::string path = eomgen::test::model_path("puma560.yaml");
    const Model m = eomgen::load_model(path);
    ASSERT_EQ(warnings_of(m).size(), 2u);
    // At the value of link1's and link3's `inertia:` (`{ixx: ...}`, the link's sixth line).
    EXPECT_EQ(warnings_of(m)[0].where.line, m.links[0].where.line + 5);
    EXPECT_EQ(warnings_of(m)[0].where.column, 14);
    EXPECT_EQ(warnings_of(m)[1].where.line, m.links[2].where.line + 5);
    EXPECT_EQ(warnings_of(m)[0].message,
              "inertia of link 'link1' breaks the triangle inequality: principal moments 0, 0, 0.35, and 0 + 0 < 0.35 "
              "(each principal moment must be at most the sum of the other two); used as given (inconsistent "
              "inertia allowed)");
    EXPECT_EQ(warnings_of(m)[1].message,
              "inertia of link 'link3' breaks the triangle inequality: principal moments 0.0125, 0.066, 0.086, and "
              "0.0125 + 0.066 < 0.086 (each principal moment must be at most the sum of the other two); used as "
              "given (inconsistent inertia allowed)");
    EXPECT_EQ(warnings_of(m)[1].text().rfind(path + ":" + std::to_string(warnings_of(m)[1].where.line) + ":14: warning: ", 0), 0u)
        << warnings_of(m)[1].text();
}

// ---------------------------------------------------------------------------
// Values and defaults.

namespace {
const char* const one_link_head = "name: one\nlinks:\n  - name: link1\n";
}

TEST(ModelParserValues, DecimalLiteralsAreExactRationals) {
    const Model m = parse(std::string("name: one\nparameters:\n  a: 0.15\n  b: 1.5e-3\n  c: 2E2\n") +
                          "links:\n  - name: link1\n    joint: {name: q1}\n    mass: 0.15\n"
                          "    com: [0.1 + 0.2, .5, 3.]\n");
    const GiNaC::ex mass = m.links[0].mass;
    ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(mass));
    EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(mass).is_rational());
    EXPECT_TRUE(mass.is_equal(GiNaC::numeric(3, 20)));
    EXPECT_TRUE(m.find_parameter("a")->exact_value.is_equal(GiNaC::numeric(3, 20)));
    EXPECT_DOUBLE_EQ(*m.find_parameter("a")->value, 0.15);
    EXPECT_TRUE(m.find_parameter("b")->exact_value.is_equal(GiNaC::numeric(3, 2000)));
    EXPECT_TRUE(m.find_parameter("c")->exact_value.is_equal(GiNaC::numeric(200)));
    EXPECT_TRUE(m.links[0].com[0].is_equal(GiNaC::numeric(3, 10)));  // exactly, not 0.30000000000000004
    EXPECT_TRUE(m.links[0].com[1].is_equal(GiNaC::numeric(1, 2)));
    EXPECT_TRUE(m.links[0].com[2].is_equal(GiNaC::numeric(3)));
}

TEST(ModelParserValues, PiAndFunctions) {
    const Model m = parse(std::string(one_link_head) +
                          "    joint: {name: q1}\n    origin: {rpy: [pi/2, 0, 0], xyz: [sqrt(4), cos(0), exp(0)]}\n");
    EXPECT_TRUE(same(m.links[0].pre.p[0], 2));
    EXPECT_TRUE(same(m.links[0].pre.p[1], 1));
    EXPECT_TRUE(same(m.links[0].pre.p[2], 1));
    // Rx(pi/2) maps y to z.
    EXPECT_TRUE(same(m.links[0].pre.R[2][1], 1));
}

TEST(ModelParserValues, NonUnitAxisIsNormalised) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1, axis: [0, 2, 0]}\n");
    const auto& a = m.coordinate(0).axis;
    EXPECT_TRUE(a[0].is_equal(0));
    EXPECT_TRUE(a[1].is_equal(1));
    EXPECT_TRUE(a[2].is_equal(0));

    const Model m2 = parse(std::string(one_link_head) + "    joint: {name: q1, axis: [1, 1, 0]}\n");
    const auto& b = m2.coordinate(0).axis;
    EXPECT_TRUE(same(b[0] * b[0], GiNaC::numeric(1, 2)));
    EXPECT_TRUE(same(b[0], b[1]));
    EXPECT_TRUE(b[2].is_zero());
    const double n = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(b[0])).to_double();
    EXPECT_NEAR(n, 1 / std::sqrt(2.0), 1e-15);
}

TEST(ModelParserValues, DefaultAxisIsZ) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n");
    const auto& a = m.coordinate(0).axis;
    EXPECT_TRUE(a[0].is_zero() && a[1].is_zero() && a[2].is_equal(1));
    EXPECT_EQ(m.coordinate(0).type, eomgen::JointType::Revolute);
    EXPECT_TRUE(m.links[0].mass.is_zero());
    EXPECT_FALSE(m.links[0].has_inertia);
}

TEST(ModelParserValues, GravityDefaultsToMinusZWithGAdded) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n");
    // Said so: a planar model in the xy-plane would otherwise move without gravity unawares.
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0].text(),
              "test.yaml:1:1: warning: the model gives no 'gravity' and no parameter g: gravity is [0, 0, -g] with a "
              "parameter g = 9.81 added (write 'gravity: [0, 0, 0]' for none)");
    const eomgen::Parameter* g = m.find_parameter("g");
    ASSERT_NE(g, nullptr);
    ASSERT_TRUE(g->value.has_value());
    EXPECT_DOUBLE_EQ(*g->value, 9.81);
    EXPECT_TRUE(g->exact_value.is_equal(GiNaC::numeric(981, 100)));
    EXPECT_TRUE(m.gravity[0].is_zero());
    EXPECT_TRUE(m.gravity[1].is_zero());
    EXPECT_TRUE(same(m.gravity[2], -g->symbol));
}

TEST(ModelParserValues, GravityDefaultUsesADeclaredG) {
    const Model m = parse("name: one\nparameters:\n  g: 9.80665\nlinks:\n  - name: link1\n    joint: {name: q1}\n");
    ASSERT_EQ(m.parameters.size(), 1u);
    const eomgen::Parameter* g = m.find_parameter("g");
    EXPECT_DOUBLE_EQ(*g->value, 9.80665);
    EXPECT_TRUE(same(m.gravity[2], -g->symbol));
}

TEST(ModelParserValues, GivenGravityAddsNoG) {
    const Model m = parse(std::string("name: one\ngravity: [0, -9.81, 0]\n") +
                          "links:\n  - name: link1\n    joint: {name: q1}\n");
    EXPECT_EQ(m.find_parameter("g"), nullptr);
    EXPECT_TRUE(m.gravity[1].is_equal(GiNaC::numeric(-981, 100)));
}

TEST(ModelParserValues, ParameterWithoutValue) {
    const Model m = parse(std::string("name: one\nparameters:\n  k:\n  m: {latex: 'm'}\n") +
                          "links:\n  - name: link1\n    joint: {name: q1, spring: k}\n    mass: m\n");
    EXPECT_FALSE(m.find_parameter("k")->value.has_value());
    EXPECT_FALSE(m.find_parameter("m")->value.has_value());
    EXPECT_EQ(m.find_parameter("m")->latex, "m");
    EXPECT_EQ(m.default_values().size(), 1u);  // only the added g
}

TEST(ModelParserValues, FixedJointsHaveNoCoordinate) {
    const Model m = parse(
        "name: tree\nlinks:\n"
        "  - name: a\n    joint: {name: q1}\n"
        "  - name: tool\n    joint: {type: fixed}\n    origin: {xyz: [1, 0, 0]}\n"
        "  - name: b\n    parent: a\n    joint: {name: q2, type: prismatic, axis: [1, 0, 0]}\n");
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"q1", "q2"}));
    EXPECT_EQ(m.coordinate_index(1), -1);
    EXPECT_EQ(m.coordinate_index(2), 1);
    EXPECT_EQ(m.links[1].parent, 0);
    EXPECT_EQ(m.links[2].parent, 0);
}

TEST(ModelParserValues, EmptyValueIsReportedAtItsKey) {
    // yaml-cpp places an empty value at the next token; the parser reports its key.
    try {
        parse("name: one\nlinks:\n  - name: link1\n    joint: {name: q1}\n    mass:\n");
        FAIL() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().line, 5);
        EXPECT_EQ(e.where().column, 5);
    }
}

// ---------------------------------------------------------------------------
// Physically inconsistent inertia: an error naming the inequality and the principal
// moments, a warning when the model or the caller allows it.

namespace {

// Link 3 of PUMA 560 as published: 0.0125 + 0.066 < 0.086. The inertia value is at 7:14.
const char* const triangle_model =
    "name: arm\n"
    "links:\n"
    "  - name: link3\n"
    "    joint: {name: q1}\n"
    "    mass: 1\n"
    "    com: [0.1, 0, 0]\n"
    "    inertia: {ixx: 0.066, iyy: 0.086, izz: 0.0125}\n";

const std::string triangle_message =
    "inertia of link 'link3' breaks the triangle inequality: principal moments 0.0125, 0.066, 0.086, and "
    "0.0125 + 0.066 < 0.086 (each principal moment must be at most the sum of the other two)";

std::string error_of(const std::string& text, const eomgen::ModelOptions& options = {}) {
    try {
        eomgen::parse_model(text, "test.yaml", options);
    } catch (const ModelError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST(ModelParserInertia, TriangleInequalityErrorNamesTheInequalityAndTheMoments) {
    EXPECT_EQ(error_of(triangle_model),
              "test.yaml:7:14: error: " + triangle_message +
                  "; to use it as given, set 'allow_inconsistent_inertia: true' in the model or pass "
                  "--allow-inconsistent-inertia");
}

TEST(ModelParserInertia, NotPositiveSemiDefiniteErrorNamesTheNegativeMoment) {
    const std::string e = error_of(std::string(one_link_head) + "    joint: {name: q1}\n" +
                                   "    inertia: {ixx: 1, iyy: 2, izz: 3, ixy: 2}\n");
    // Eigenvalues of [[1, 2], [2, 2]]: (3 -+ sqrt(17))/2 = -0.561553, 3.56155; and 3.
    EXPECT_EQ(e.rfind("test.yaml:5:14: error: inertia of link 'link1' is not positive semi-definite: principal moments "
                      "-0.561553, 3, 3.56155, and -0.561553 < 0 (no principal moment may be negative); to use it as "
                      "given",
                      0),
              0u)
        << e;
}

TEST(ModelParserInertia, MomentsGetMoreDigitsWhenSixWouldHideTheInequality) {
    const std::string e = error_of(std::string(one_link_head) + "    joint: {name: q1}\n" +
                                   "    inertia: {ixx: 0.5, iyy: 0.5, izz: 1.0000001}\n");
    EXPECT_NE(e.find("principal moments 0.5, 0.5, 1.0000001, and 0.5 + 0.5 < 1.0000001 "), std::string::npos) << e;
}

TEST(ModelParserInertia, ModelKeyMakesItAWarningAtTheSameLocation) {
    const std::string text = std::string(triangle_model).insert(std::string("name: arm\n").size(),
                                                                 "allow_inconsistent_inertia: true\n");
    Model m;
    ASSERT_NO_THROW(m = parse(text));
    ASSERT_EQ(warnings_of(m).size(), 1u);
    EXPECT_EQ(warnings_of(m)[0].where.file, "test.yaml");
    EXPECT_EQ(warnings_of(m)[0].where.line, 8);  // one line further down than in triangle_model
    EXPECT_EQ(warnings_of(m)[0].where.column, 14);
    EXPECT_EQ(warnings_of(m)[0].text(),
              "test.yaml:8:14: warning: " + triangle_message + "; used as given (inconsistent inertia allowed)");
    // The tensor is used as written.
    EXPECT_TRUE(m.links[0].inertia[0][0].is_equal(GiNaC::numeric(66, 1000)));
    EXPECT_TRUE(m.links[0].inertia[1][1].is_equal(GiNaC::numeric(86, 1000)));
    EXPECT_TRUE(m.links[0].inertia[2][2].is_equal(GiNaC::numeric(125, 10000)));
}

TEST(ModelParserInertia, ModelKeyFalseKeepsTheErrorAndOptionsAllowIt) {
    const std::string with_false = std::string(triangle_model).insert(std::string("name: arm\n").size(),
                                                                       "allow_inconsistent_inertia: false\n");
    EXPECT_EQ(error_of(with_false).rfind("test.yaml:8:14: error: " + triangle_message, 0), 0u) << error_of(with_false);
    // The caller's option (the --allow-inconsistent-inertia flag) is enough, also against `false`.
    eomgen::ModelOptions allow;
    allow.allow_inconsistent_inertia = true;
    for (const std::string& text : {std::string(triangle_model), with_false}) {
        Model m;
        ASSERT_NO_THROW(m = eomgen::parse_model(text, "test.yaml", allow));
        ASSERT_EQ(warnings_of(m).size(), 1u);
        EXPECT_EQ(warnings_of(m)[0].message, triangle_message + "; used as given (inconsistent inertia allowed)");
    }
}

TEST(ModelParserInertia, ModelKeyMustBeABoolean) {
    for (const char* value : {"yes", "1", "[true]"}) {
        const std::string text = std::string(triangle_model).insert(std::string("name: arm\n").size(),
                                                                     std::string("allow_inconsistent_inertia: ") + value + "\n");
        const std::string e = error_of(text);
        EXPECT_EQ(e.rfind("test.yaml:2:29: error: allow_inconsistent_inertia must be true or false", 0), 0u) << e;
    }
    EXPECT_NE(error_of(std::string("name: arm\nallow_inconsistent_inertia:\n") + (triangle_model + 10))
                  .find("test.yaml:2:1: error: allow_inconsistent_inertia must be true or false"),
              std::string::npos)
        << error_of(std::string("name: arm\nallow_inconsistent_inertia:\n") + (triangle_model + 10));
    for (const char* value : {"True", "TRUE"}) {
        const std::string text = std::string(triangle_model).insert(std::string("name: arm\n").size(),
                                                                     std::string("allow_inconsistent_inertia: ") + value + "\n");
        EXPECT_EQ(warnings_of(parse(text)).size(), 1u) << value;
    }
}

TEST(ModelParserInertia, ConsistentModelsHaveNoWarnings) {
    EXPECT_TRUE(
        warnings_of(parse(std::string(one_link_head) + "    joint: {name: q1}\n    inertia: {ixx: 1, iyy: 1, izz: 2}\n"))
            .empty());
}

// ---------------------------------------------------------------------------
// Placement angles written as decimals just off a multiple of pi/2.

TEST(ModelParserAngles, RightAngleTextIsWhatTheParserReads) {
    EXPECT_EQ(eomgen::right_angle_text(0), "0");
    EXPECT_EQ(eomgen::right_angle_text(1), "pi/2");
    EXPECT_EQ(eomgen::right_angle_text(-1), "-pi/2");
    EXPECT_EQ(eomgen::right_angle_text(2), "pi");
    EXPECT_EQ(eomgen::right_angle_text(-2), "-pi");
    EXPECT_EQ(eomgen::right_angle_text(3), "3*pi/2");
    EXPECT_EQ(eomgen::right_angle_text(-3), "-3*pi/2");
    EXPECT_EQ(eomgen::right_angle_text(4), "2*pi");
    EXPECT_EQ(eomgen::right_angle_text(-6), "-3*pi");
}

TEST(ModelParserAngles, OriginRpyNearPiOver2WarnsAtTheValueAndKeepsIt) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n" +
                          "    origin: {rpy: [1.5707963268, 0, -3.1415926536], xyz: [0, 0, 1]}\n");
    ASSERT_EQ(warnings_of(m).size(), 2u);
    EXPECT_EQ(warnings_of(m)[0].text(),
              "test.yaml:5:20: warning: 1.5707963268 is within 5.1e-12 of pi/2; write 'pi/2' to make the zeros exact");
    EXPECT_EQ(warnings_of(m)[1].text(),
              "test.yaml:5:37: warning: -3.1415926536 is within 1e-11 of -pi; write '-pi' to make the zeros exact");
    // Not replaced: R = Rz(yaw) Rx(roll) of the exact decimals, so cos(roll) and
    // sin(yaw) are the tiny non-zero numbers, not the exact zeros of pi/2 and -pi.
    auto value = [](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); };
    EXPECT_NEAR(value(m.links[0].pre.R[2][2]), -5.1034e-12, 1e-15);  // cos(1.5707963268)
    EXPECT_NEAR(value(m.links[0].pre.R[1][0]), 1.0207e-11, 1e-15);   // sin(-3.1415926536)
    EXPECT_TRUE(same(m.links[0].pre.p[2], 1));
}

TEST(ModelParserAngles, DhAndMdhAlphaAndThetaAreChecked) {
    const Model m = parse(
        "name: arm\nlinks:\n"
        "  - name: a\n    joint: {name: q1}\n    dh: {a: 1, alpha: -1.5707963268, d: 0, theta: 3.1415926536/2}\n"
        "  - name: b\n    joint: {name: q2}\n"
        "    mdh:\n      alpha: 4.71238898\n      theta: 6.2831853072\n      a: 1e-12\n");
    ASSERT_EQ(warnings_of(m).size(), 4u);
    EXPECT_EQ(warnings_of(m)[0].text(),
              "test.yaml:5:23: warning: -1.5707963268 is within 5.1e-12 of -pi/2; write '-pi/2' to make the zeros exact");
    EXPECT_EQ(warnings_of(m)[1].text(),
              "test.yaml:5:51: warning: 3.1415926536/2 is within 5.1e-12 of pi/2; write 'pi/2' to make the zeros exact");
    EXPECT_EQ(warnings_of(m)[2].text(),
              "test.yaml:9:14: warning: 4.71238898 is within 3.8e-10 of 3*pi/2; write '3*pi/2' to make the zeros exact");
    EXPECT_EQ(warnings_of(m)[3].text(),
              "test.yaml:10:14: warning: 6.2831853072 is within 2e-11 of 2*pi; write '2*pi' to make the zeros exact");
    // `a` is a length, not an angle: 1e-12 is not checked.
    EXPECT_EQ(m.links[0].placement, eomgen::PlacementKind::DH);
    EXPECT_EQ(m.links[1].placement, eomgen::PlacementKind::MDH);
}

TEST(ModelParserAngles, ExactFarAndParameterAnglesGiveNoWarning) {
    const Model m = parse(
        "name: arm\nparameters:\n  al: 1.5707963268\nlinks:\n"
        "  - name: a\n    joint: {name: q1}\n    dh: {alpha: pi/2, theta: 2*pi/4}\n"
        "  - name: b\n    joint: {name: q2}\n    dh: {alpha: al, theta: 1.5708}\n"      // a parameter; 3.7e-6 off
        "  - name: c\n    joint: {name: q3}\n    origin: {rpy: [0, -pi, 3*pi/2]}\n"
        "  - name: d\n    joint: {name: q4}\n    mdh: {alpha: al/2 + pi/4, theta: 0.0}\n");
    for (const auto& w : warnings_of(m)) ADD_FAILURE() << w.text();
}

TEST(ModelParserAngles, TinyNonZeroAngleSuggestsZero) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n    dh: {theta: 2e-10}\n");
    ASSERT_EQ(warnings_of(m).size(), 1u);
    EXPECT_EQ(warnings_of(m)[0].message, "2e-10 is within 2e-10 of 0; write '0' to make the zeros exact");
}

// ---------------------------------------------------------------------------
// The same through the eomgen program: warnings on stderr, the derivation goes on.

namespace {

struct ProgramRun {
    int status = -1;
    std::string out, err;
};

// Runs `eomgen ARGS` with stdout and stderr captured separately.
ProgramRun eomgen_run(const std::string& dir, const std::string& args) {
    const std::string err = dir + "/stderr.txt";
    const auto r = eomgen::test::run_command(eomgen::test::eomgen_binary() + " " + args + " 2>'" + err + "'", false);
    return ProgramRun{r.status, r.output, eomgen::test::read_file(err)};
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(ModelParserCli, InconsistentInertiaIsExit2WithoutTheFlagAndAWarningWithIt) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen-inertia-cli");
    const std::string model = dir + "/arm.yaml", json = dir + "/arm.json";
    write_file(model, triangle_model);

    const ProgramRun rejected = eomgen_run(dir, "derive '" + model + "' -q --json '" + json + "'");
    EXPECT_EQ(rejected.status, 2) << rejected.err;
    EXPECT_EQ(without_gravity_note(rejected.err), model + ":7:14: error: " + triangle_message +
                                "; to use it as given, set 'allow_inconsistent_inertia: true' in the model or pass "
                                "--allow-inconsistent-inertia\n");
    EXPECT_FALSE(fs::exists(json)) << "an output file was written for a rejected model";

    const ProgramRun allowed = eomgen_run(dir, "derive '" + model + "' -q --json '" + json + "' --allow-inconsistent-inertia");
    EXPECT_EQ(allowed.status, 0) << allowed.err;
    EXPECT_EQ(without_gravity_note(allowed.err), model + ":7:14: warning: " + triangle_message + "; used as given (inconsistent inertia allowed)\n");
    EXPECT_TRUE(fs::exists(json));

    // check and simulate take the flag too.
    const std::string expected = dir + "/arm.expected.yaml";
    write_file(expected, "G: ['0']\n");
    EXPECT_EQ(eomgen_run(dir, "check '" + model + "' '" + expected + "'").status, 2);
    const ProgramRun checked = eomgen_run(dir, "check '" + model + "' '" + expected + "' --allow-inconsistent-inertia");
    EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
    EXPECT_NE(checked.err.find(model + ":7:14: warning: inertia of link 'link3'"), std::string::npos) << checked.err;
    const std::string csv = dir + "/run.csv";
    const std::string simulate = "simulate '" + model + "' --to 0.1 --duration 0.1 --evaluator tape -q --out '" + csv + "'";
    EXPECT_EQ(eomgen_run(dir, simulate).status, 2);
    EXPECT_FALSE(fs::exists(csv));
    const ProgramRun simulated = eomgen_run(dir, simulate + " --allow-inconsistent-inertia");
    EXPECT_EQ(simulated.status, 0) << simulated.err;
    EXPECT_NE(simulated.err.find(model + ":7:14: warning: inertia of link 'link3'"), std::string::npos) << simulated.err;
    EXPECT_TRUE(fs::exists(csv));
    fs::remove_all(dir);
}

TEST(ModelParserCli, ModelKeyWarnsThroughTheProgram) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen-inertia-key");
    const std::string model = dir + "/arm.yaml";
    write_file(model, std::string("name: arm\nallow_inconsistent_inertia: true\n") + (triangle_model + 10));
    const ProgramRun r = eomgen_run(dir, "derive '" + model + "' -q");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(without_gravity_note(r.err), model + ":8:14: warning: " + triangle_message + "; used as given (inconsistent inertia allowed)\n");
    fs::remove_all(dir);
}

TEST(ModelParserCli, NearRightAngleWarnsAndTheDerivationGoesOn) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen-angle-cli");
    const std::string model = dir + "/arm.yaml";
    write_file(model, std::string(one_link_head) + "    joint: {name: q1}\n    mass: 1\n    com: [1, 0, 0]\n" +
                          "  - name: link2\n    joint: {name: q2}\n    dh: {a: 1, alpha: 1.5707963268}\n    mass: 1\n" +
                          "    com: [1, 0, 0]\n");
    const ProgramRun r = eomgen_run(dir, "derive '" + model + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(without_gravity_note(r.err), model + ":9:23: warning: 1.5707963268 is within 5.1e-12 of pi/2; write 'pi/2' to make the zeros exact\n");
    EXPECT_NE(r.out.find("M11"), std::string::npos) << r.out;  // the summary is printed as usual
    fs::remove_all(dir);
}

TEST(ModelParserCli, BuiltinModelHasNoWarnings) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen-builtin-cli");
    const ProgramRun r = eomgen_run(dir, "derive -q");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    fs::remove_all(dir);
}

TEST(ModelParserCli, HelpDocumentsTheFlag) {
    const std::string dir = eomgen::test::make_temp_dir("eomgen-help-cli");
    for (const char* command : {"derive", "check", "simulate", "identify"}) {
        const ProgramRun r = eomgen_run(dir, std::string(command) + " --help");
        EXPECT_NE(r.out.find("--allow-inconsistent-inertia"), std::string::npos) << command;
    }
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// What a textbook model leaves out.

TEST(ModelParserTextbook, PlanarLinksMayGiveIzzAlone) {
    // Every joint about z: ω of each link is along its z axis, and izz is all that enters.
    const Model m = parse(
        "name: planar\ngravity: [0, -9.81, 0]\nparameters:\n  I1: 0.5\n  I2: 0.25\nlinks:\n"
        "  - name: a\n    joint: {name: q1, axis: [0, 0, 1]}\n    mass: 1\n    com: [0.5, 0, 0]\n"
        "    inertia: {izz: I1}\n"
        "  - name: b\n    joint: {name: q2, axis: [0, 0, -1]}\n    origin: {xyz: [1, 0, 0], rpy: [0, 0, 0.3]}\n"
        "    mass: 1\n    com: [0.5, 0, 0]\n    inertia: {izz: I2}\n");
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_TRUE(same(m.links[1].inertia[2][2], m.find_parameter("I2")->symbol));
    EXPECT_TRUE(m.links[1].inertia[0][0].is_zero());
}

TEST(ModelParserTextbook, IzzAloneBehindATiltedJointIsAnErrorThatSaysWhy) {
    const std::string e = error_of(
        "name: spatial\ngravity: [0, 0, -9.81]\nlinks:\n"
        "  - name: a\n    joint: {name: q1, axis: [0, 0, 1]}\n    mass: 1\n"
        "  - name: b\n    joint: {name: q2, axis: [1, 0, 0]}\n    mass: 1\n    inertia: {izz: 0.5}\n");
    EXPECT_EQ(e.rfind("test.yaml:10:14: error: inertia of link 'b' breaks the triangle inequality", 0), 0u) << e;
    EXPECT_NE(e.find("only izz is given, which is enough only for a link that turns about its own z axis alone"),
              std::string::npos)
        << e;
    // Given with the other moments (zero), it is checked as before, without the hint.
    const std::string full = error_of(
        "name: spatial\ngravity: [0, 0, -9.81]\nlinks:\n"
        "  - name: a\n    joint: {name: q1, axis: [0, 0, 1]}\n    mass: 1\n"
        "  - name: b\n    joint: {name: q2, axis: [1, 0, 0]}\n    mass: 1\n    inertia: {ixx: 0, izz: 0.5}\n");
    EXPECT_NE(full.find("breaks the triangle inequality"), std::string::npos) << full;
    EXPECT_EQ(full.find("only izz"), std::string::npos) << full;
}

TEST(ModelParserTextbook, AnUnusedParameterIsAWarningAtIt) {
    const Model m = parse("name: one\ngravity: [0, 0, -g]\nparameters:\n  g: 9.81\n  m1: 2\n  l2: 1\n"
                          "  k: {value: 3, doc: 'spring'}\n"
                          "links:\n  - name: link1\n    joint: {name: q1}\n    mass: m1\n");
    // Nothing reads l2 or k.
    ASSERT_EQ(m.warnings.size(), 2u);
    EXPECT_EQ(m.warnings[0].text(),
              "test.yaml:6:3: warning: parameter 'l2' is not used by the model: it does not enter the dynamics");
    EXPECT_EQ(m.warnings[1].text(),
              "test.yaml:7:3: warning: parameter 'k' is not used by the model: it does not enter the dynamics");
}
