// The model file parser (contract §1): every malformed file in tests/malformed/ is
// rejected with the location and message its first line announces, and every model
// in models/ is accepted and read as intended.
//
// Test names all contain `model_parser` (for `ctest -R model_parser`).
//
// A malformed file's first line is `# expect: LINE:COL: SUBSTRING`: load_model must
// throw ModelError whose what() starts with `PATH:LINE:COL: error: ` and contains
// SUBSTRING.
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

INSTANTIATE_TEST_SUITE_P(model_parser, MalformedModel, ::testing::ValuesIn(files_in(malformed_dir(), ".yaml")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

TEST(model_parser_corpus, HasAtLeast35Files) { EXPECT_GE(files_in(malformed_dir(), ".yaml").size(), 35u); }

TEST(model_parser_values, MissingFileIsAModelError) {
    const std::string path = malformed_dir() + "/does_not_exist.yaml";
    try {
        eomgen::load_model(path);
        FAIL() << "a missing file was accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": error: ", 0), 0u) << e.what();
    }
}

TEST(model_parser_values, ParseModelNamesTheFileInMessages) {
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
}

INSTANTIATE_TEST_SUITE_P(model_parser, ExampleModel, ::testing::ValuesIn(files_in(models_dir(), ".yaml")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return test_name(info.param); });

TEST(model_parser_models, AllExpectedFilesExist) {
    for (const char* f : {"two_link_planar", "two_link_general", "cart_spring_pendulum", "three_link_planar",
                          "scara", "puma560"})
        EXPECT_TRUE(fs::exists(eomgen::test::model_path(std::string(f) + ".yaml"))) << f;
}

TEST(model_parser_models, BuiltinEqualsTwoLinkPlanarFile) {
    EXPECT_EQ(eomgen::builtin_model_yaml(), eomgen::test::read_file(eomgen::test::model_path("two_link_planar.yaml")));
    const Model m = eomgen::builtin_model();
    EXPECT_EQ(m.name, "two_link_planar");
    EXPECT_EQ(m.source, "<built-in>");
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2"}));
}

TEST(model_parser_models, TwoLinkPlanar) {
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

TEST(model_parser_models, TwoLinkGeneral) {
    const Model m = eomgen::load_model(eomgen::test::model_path("two_link_general.yaml"));
    ASSERT_EQ(m.dof(), 2);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2"}));
    for (const char* p : {"m1", "m2", "l1", "l2", "lc1", "lc2", "I1", "I2", "g"})
        EXPECT_NE(m.find_parameter(p), nullptr) << p;
    EXPECT_DOUBLE_EQ(value_of(m, "lc1"), 0.5);
    EXPECT_TRUE(same(m.find_parameter("I1")->exact_value, GiNaC::numeric(1, 12)));
    const GiNaC::ex I2 = m.find_parameter("I2")->symbol, l1 = m.find_parameter("l1")->symbol;
    EXPECT_TRUE(same(m.links[1].inertia[2][2], I2));
    EXPECT_TRUE(same(m.links[1].pre.p[0], l1));
    EXPECT_TRUE(same(m.links[1].com[0], m.find_parameter("lc2")->symbol));
}

TEST(model_parser_models, CartSpringPendulum) {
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

TEST(model_parser_models, ThreeLinkPlanar) {
    const Model m = eomgen::load_model(eomgen::test::model_path("three_link_planar.yaml"));
    ASSERT_EQ(m.dof(), 3);
    EXPECT_EQ(coordinate_names(m), (std::vector<std::string>{"theta1", "theta2", "theta3"}));
    EXPECT_DOUBLE_EQ(value_of(m, "m3"), 1.0);
    EXPECT_DOUBLE_EQ(value_of(m, "L3"), 1.0);
    EXPECT_EQ(m.links[2].parent, 1);
}

TEST(model_parser_models, Scara) {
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

TEST(model_parser_models, Puma560IsDenavitHartenbergWithSymbolicParameters) {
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
    EXPECT_DOUBLE_EQ(value_of(m, "Iyy1"), 0.35);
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

// ---------------------------------------------------------------------------
// Values and defaults.

namespace {
const char* const one_link_head = "name: one\nlinks:\n  - name: link1\n";
}

TEST(model_parser_values, DecimalLiteralsAreExactRationals) {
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

TEST(model_parser_values, PiAndFunctions) {
    const Model m = parse(std::string(one_link_head) +
                          "    joint: {name: q1}\n    origin: {rpy: [pi/2, 0, 0], xyz: [sqrt(4), cos(0), exp(0)]}\n");
    EXPECT_TRUE(same(m.links[0].pre.p[0], 2));
    EXPECT_TRUE(same(m.links[0].pre.p[1], 1));
    EXPECT_TRUE(same(m.links[0].pre.p[2], 1));
    // Rx(pi/2) maps y to z.
    EXPECT_TRUE(same(m.links[0].pre.R[2][1], 1));
}

TEST(model_parser_values, NonUnitAxisIsNormalised) {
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

TEST(model_parser_values, DefaultAxisIsZ) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n");
    const auto& a = m.coordinate(0).axis;
    EXPECT_TRUE(a[0].is_zero() && a[1].is_zero() && a[2].is_equal(1));
    EXPECT_EQ(m.coordinate(0).type, eomgen::JointType::Revolute);
    EXPECT_TRUE(m.links[0].mass.is_zero());
    EXPECT_FALSE(m.links[0].has_inertia);
}

TEST(model_parser_values, GravityDefaultsToMinusZWithGAdded) {
    const Model m = parse(std::string(one_link_head) + "    joint: {name: q1}\n");
    const eomgen::Parameter* g = m.find_parameter("g");
    ASSERT_NE(g, nullptr);
    ASSERT_TRUE(g->value.has_value());
    EXPECT_DOUBLE_EQ(*g->value, 9.81);
    EXPECT_TRUE(g->exact_value.is_equal(GiNaC::numeric(981, 100)));
    EXPECT_TRUE(m.gravity[0].is_zero());
    EXPECT_TRUE(m.gravity[1].is_zero());
    EXPECT_TRUE(same(m.gravity[2], -g->symbol));
}

TEST(model_parser_values, GravityDefaultUsesADeclaredG) {
    const Model m = parse("name: one\nparameters:\n  g: 9.80665\nlinks:\n  - name: link1\n    joint: {name: q1}\n");
    ASSERT_EQ(m.parameters.size(), 1u);
    const eomgen::Parameter* g = m.find_parameter("g");
    EXPECT_DOUBLE_EQ(*g->value, 9.80665);
    EXPECT_TRUE(same(m.gravity[2], -g->symbol));
}

TEST(model_parser_values, GivenGravityAddsNoG) {
    const Model m = parse(std::string("name: one\ngravity: [0, -9.81, 0]\n") +
                          "links:\n  - name: link1\n    joint: {name: q1}\n");
    EXPECT_EQ(m.find_parameter("g"), nullptr);
    EXPECT_TRUE(m.gravity[1].is_equal(GiNaC::numeric(-981, 100)));
}

TEST(model_parser_values, ParameterWithoutValue) {
    const Model m = parse(std::string("name: one\nparameters:\n  k:\n  m: {latex: 'm'}\n") +
                          "links:\n  - name: link1\n    joint: {name: q1, spring: k}\n    mass: m\n");
    EXPECT_FALSE(m.find_parameter("k")->value.has_value());
    EXPECT_FALSE(m.find_parameter("m")->value.has_value());
    EXPECT_EQ(m.find_parameter("m")->latex, "m");
    EXPECT_EQ(m.default_values().size(), 1u);  // only the added g
}

TEST(model_parser_values, FixedJointsHaveNoCoordinate) {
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

TEST(model_parser_values, EmptyValueIsReportedAtItsKey) {
    // yaml-cpp places an empty value at the next token; the parser reports its key.
    try {
        parse("name: one\nlinks:\n  - name: link1\n    joint: {name: q1}\n    mass:\n");
        FAIL() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.where().line, 5);
        EXPECT_EQ(e.where().column, 5);
    }
}
