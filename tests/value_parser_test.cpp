// The values of eomgen simulate's options (simulation/value_parser.hpp): expressions
// over the parameters at the run's values, lists per joint and per via point,
// NAME=VALUE assignments, the run's and the plant's parameter values, and the
// message of every bad value.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "simulation/value_parser.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

const Model& lecture2() {
    static const Model m = load_model(test::model_path("two_link_general.yaml"));
    return m;
}

std::vector<double> defaults(const Model& m) {
    std::vector<double> v;
    for (const auto& p : m.parameters) v.push_back(p.value.value_or(NAN));
    return v;
}

size_t index_of(const Model& m, const std::string& name) {
    return static_cast<size_t>(m.find_parameter(name) - m.parameters.data());
}

// The message of the std::invalid_argument that `f` throws ("" when none).
template <class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(ValueParser, ExpressionsOverTheParametersAtTheRunsValues) {
    const Model& m = lecture2();
    std::vector<double> values = defaults(m);
    values[index_of(m, "l1")] = 0.25;
    const ValueParser parse(m, values);
    EXPECT_DOUBLE_EQ(parse.value("--to", "pi/2"), M_PI / 2);
    EXPECT_DOUBLE_EQ(parse.value("--to", " 2*l1 + sqrt(4) "), 2.5);
    EXPECT_DOUBLE_EQ(parse.value("--gains", "0.1"), 0.1);
    EXPECT_EQ(parse.list("--gains", "100, 20"), (std::vector<double>{100, 20}));
    EXPECT_EQ(parse.joints("--from", "0,-l1", m), (std::vector<double>{0, -0.25}));
    const auto via = parse.points("--via", "1, 2; 3,4 ;l1, 0", m);
    ASSERT_EQ(via.size(), 3u);
    EXPECT_EQ(via[0], (std::vector<double>{1, 2}));
    EXPECT_EQ(via[1], (std::vector<double>{3, 4}));
    EXPECT_EQ(via[2], (std::vector<double>{0.25, 0}));
}

TEST(ValueParser, BadValuesNameTheOption) {
    const Model& m = lecture2();
    const ValueParser parse(m, defaults(m));
    EXPECT_EQ(error_of([&] { parse.value("--to", ""); }), "--to: empty value");
    EXPECT_EQ(error_of([&] { parse.joints("--to", "pi/2, ", m); }), "--to: empty value");
    EXPECT_EQ(error_of([&] { parse.joints("--to", "pi/2, nonsense", m); }),
              "--to: 'nonsense': unknown name 'nonsense' in 'nonsense' (declare it under parameters)");
    EXPECT_EQ(error_of([&] { parse.joints("--to", "pi/2", m); }),
              "--to: expected 2 comma-separated values (theta1, theta2), got 1");
    EXPECT_EQ(error_of([&] { parse.points("--via", "0.5, 0.5; 1", m); }),
              "--via: expected 2 comma-separated values (theta1, theta2), got 1");
    EXPECT_EQ(error_of([&] { parse.points("--via", "0.5, 0.5;", m); }),
              "--via: expected 2 comma-separated values (theta1, theta2), got 0");
    EXPECT_EQ(error_of([&] { parse.value("--qd0", "theta1"); }),
              "--qd0: 'theta1': unknown name 'theta1' in 'theta1' (declare it under parameters)");
    EXPECT_EQ(error_of([&] { parse.value("--to", "10^400"); }), "--to: '10^400': value is not finite");
    const std::string syntax = error_of([&] { parse.value("--to", "(1"); });
    EXPECT_EQ(syntax.rfind("--to: '(1': ", 0), 0u) << syntax;
}

TEST(ValueParser, ParameterAssignments) {
    const Model& m = lecture2();
    const auto a = parameter_assignments("--set", " m2 = 2*m1 ,g=0", m);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0], std::make_pair(index_of(m, "m2"), std::string("2*m1")));
    EXPECT_EQ(a[1], std::make_pair(index_of(m, "g"), std::string("0")));
    EXPECT_TRUE(parameter_assignments("--set", "", m).empty());
    EXPECT_EQ(error_of([&] { parameter_assignments("--mismatch", "m1", m, "FACTOR"); }),
              "--mismatch: expected NAME=FACTOR, got 'm1'");
    EXPECT_EQ(error_of([&] { parameter_assignments("--set", "g=0,", m); }), "--set: expected NAME=VALUE, got ''");
    EXPECT_EQ(error_of([&] { parameter_assignments("--mismatch", "nosuch=2", m, "FACTOR"); }),
              "--mismatch: 'nosuch' is not a parameter of two_link_general");
}

TEST(ValueParser, RunAndPlantParameterValues) {
    const Model& m = lecture2();
    // --set is evaluated at the defaults (m1 = 1), --mismatch at the run's values.
    const std::vector<double> run = run_parameter_values(m, "m2=3*m1, m1=2, g=0");
    std::vector<double> expected = defaults(m);
    expected[index_of(m, "m1")] = 2;
    expected[index_of(m, "m2")] = 3;
    expected[index_of(m, "g")] = 0;
    EXPECT_EQ(run, expected);
    const std::vector<double> plant = plant_parameter_values(m, run, "m2=1.5, l1=m1");
    expected[index_of(m, "m2")] = 4.5;
    expected[index_of(m, "l1")] = 2;
    EXPECT_EQ(plant, expected);
    EXPECT_EQ(plant_parameter_values(m, run, ""), run);
    EXPECT_EQ(error_of([&] { run_parameter_values(m, "m1=nonsense"); }),
              "--set: 'nonsense': unknown name 'nonsense' in 'nonsense' (declare it under parameters)");
    EXPECT_EQ(error_of([&] { plant_parameter_values(m, run, "m1=1/0"); }).rfind("--mismatch: '1/0': ", 0), 0u);
}

// A parameter without a default must be given with --set; a value may use the
// parameters that have one.
TEST(ValueParser, AParameterWithoutADefaultMustBeSet) {
    const Model m = parse_model(
        "name: spring\nparameters:\n  k: {doc: 'stiffness'}\n  m: {value: 2}\nlinks:\n"
        "  - name: slider\n    joint: {name: x, type: prismatic, axis: [1, 0, 0], spring: {stiffness: k}}\n"
        "    origin: {xyz: [0, 0, 0]}\n    mass: m\n",
        "spring.yaml");
    ASSERT_NE(m.find_parameter("k"), nullptr);
    EXPECT_EQ(error_of([&] { run_parameter_values(m, "m=3"); }),
              "parameter 'k' has no default value: give it with --set k=VALUE");
    const std::vector<double> v = run_parameter_values(m, "k=4*m");  // at the defaults: m = 2
    EXPECT_EQ(v[index_of(m, "k")], 8);
    EXPECT_EQ(v[index_of(m, "m")], 2);
}

}  // namespace
}  // namespace eomgen
