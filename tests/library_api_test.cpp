// The library's API (include/eomgen/) is what the program runs: every output that
// `eomgen derive` writes (C++, C, Python, MATLAB, JSON, LaTeX, PDF, HTML, the summary,
// the methods' agreement, --stats) is built here through the API alone and must be
// the program's bytes, for models and options that reach every part of it (the
// regressor and its adaptive form, a linearization, both methods, baked parameters
// and a namespace, URDF with a lock, a model with warnings, lecture-form simplification). And the API's errors:
// located ones where the program prints FILE:LINE:COL. And `eomgen check` as api::check.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "eomgen/eomgen.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

struct Case {
    std::string name;
    std::string model;               // path ("" = the built-in arm)
    std::vector<std::string> flags;  // the program's options besides the outputs
    api::Options options;            // the same, for the API
    api::CppOptions code;
    bool pdf = false;
};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// --stats without its times (milliseconds, seconds), which differ from run to run.
std::string without_times(const std::string& stats) {
    return std::regex_replace(stats, std::regex("[0-9.e+-]+ m?s\\b"), "T");
}

std::vector<Case> cases() {
    std::vector<Case> out;
    out.push_back({"builtin", "", {}, {}, {}, true});
    {
        Case c{"puma_regressor_adaptive", test::model_path("puma560.yaml"), {"--regressor", "--adaptive"}, {}, {}};
        c.options.regressor = c.options.adaptive = true;
        out.push_back(c);
    }
    {
        Case c{"cart_pole_linearized", test::model_path("cart_pole.yaml"), {"--linearize", "--at", "x=0,theta=pi"}, {}, {}};
        c.options.linearize = true;
        c.options.linearize_at = "x=0,theta=pi";
        out.push_back(c);
    }
    {
        Case c{"scara_both_baked", test::model_path("scara.yaml"),
               {"--method", "both", "--bake", "non-inertial", "--namespace", "robots::scara"}, {}, {}};
        c.options.method = api::Method::Both;
        c.code.bake = {"non-inertial"};
        c.code.namespace_name = "robots::scara";
        out.push_back(c);
    }
    {
        Case c{"gripper_newton_euler_never", test::model_path("gripper.yaml"),
               {"--method", "newton-euler", "--simplify", "never"}, {}, {}};
        c.options.method = api::Method::NewtonEuler;
        c.options.simplify = api::Simplify::Never;
        out.push_back(c);
    }
    {
        Case c{"panda_urdf_locked", test::model_path("panda.urdf"), {"--lock", "joint7=0.5", "--tip", "link7"}, {}, {}};
        c.options.locks = {"joint7=0.5"};
        c.options.urdf_tip = "link7";
        out.push_back(c);
    }
    {
        Case c{"three_link_always_baked", test::model_path("three_link_planar.yaml"), {"--simplify", "always", "--bake", "all"},
               {}, {}};
        c.options.simplify = api::Simplify::Always;
        c.code.bake = {"all"};
        out.push_back(c);
    }
    return out;
}

class LibraryApi : public testing::TestWithParam<Case> {};

TEST_P(LibraryApi, every_output_is_the_programs_bytes) {
    const Case& c = GetParam();
    const std::string dir = test::make_temp_dir("library_api_" + c.name);
    std::string command = test::eomgen_binary() + " derive";
    if (!c.model.empty()) command += " " + quoted(c.model);
    for (const auto& f : c.flags) command += " " + quoted(f);
    for (const char* o : {"cpp", "c", "python", "json", "latex", "html"})
        command += std::string(" --") + o + " " + dir + "/out." + o;
    command += " --matlab " + dir + "/armdyn.m";
    if (c.pdf) command += " --pdf " + dir + "/out.pdf";
    const auto program = test::run_command(command + " --stats 2>" + dir + "/stats.txt", false);
    ASSERT_EQ(program.status, 0) << command << "\n" << test::read_file(dir + "/stats.txt");

    const api::LoadedModel loaded = api::load(c.model, c.options);
    const api::Result r = api::derive(loaded, c.options);
    EXPECT_EQ(api::cpp_header(r, c.code), test::read_file(dir + "/out.cpp"));
    EXPECT_EQ(api::c_header(r, c.code), test::read_file(dir + "/out.c"));
    EXPECT_EQ(api::python_module(r, c.code), test::read_file(dir + "/out.python"));
    EXPECT_EQ(api::matlab_file(r, "armdyn", c.code), test::read_file(dir + "/armdyn.m"));
    EXPECT_EQ(api::json(r), test::read_file(dir + "/out.json"));
    EXPECT_EQ(api::latex(r), test::read_file(dir + "/out.latex"));
    EXPECT_EQ(api::html(r), test::read_file(dir + "/out.html"));
    if (c.pdf) {
        EXPECT_EQ(api::pdf(r), test::read_file(dir + "/out.pdf"));
    }
    // The program's stdout: the summary, then (--method both) the agreement.
    EXPECT_EQ(api::summary(r) + api::agreement(r), program.output);
    EXPECT_EQ(c.options.method == api::Method::Both, !api::agreement(r).empty());
    EXPECT_TRUE(r.methods_agree());
    // stderr: the model's warnings, then the statistics.
    std::string warnings;
    for (const auto& w : loaded.warnings()) warnings += w + "\n";
    EXPECT_EQ(without_times(warnings + api::stats(r, c.code)), without_times(test::read_file(dir + "/stats.txt")));
}

INSTANTIATE_TEST_SUITE_P(Models, LibraryApi, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// `eomgen check` is api::check: the same report and verdict, for a passing and a
// failing expected file (a factor 2 slipped into M11).
TEST(LibraryApiCheck, the_report_is_the_programs) {
    const std::string model = test::model_path("two_link_general.yaml");
    const std::string good = test::model_path("two_link_general.expected.yaml");
    const std::string dir = test::make_temp_dir("library_api_check");
    std::string wrong = test::read_file(good);
    const size_t at = wrong.find("\"m1*lc1^2 + I1");
    ASSERT_NE(at, std::string::npos);
    wrong.insert(at + 1, "2*");  // M11 with 2 m1 lc1^2
    {
        std::ofstream out(dir + "/wrong.yaml");
        out << wrong;
    }
    for (const std::string& expected : {good, dir + "/wrong.yaml"}) {
        const auto program = test::run_command(test::eomgen_binary() + " check " + quoted(model) + " " + quoted(expected),
                                               false);
        const api::CheckReport report = api::check(api::load(model), expected);
        EXPECT_EQ(report.text, program.output) << expected;
        EXPECT_EQ(report.ok() ? 0 : 1, program.status) << expected;
        EXPECT_GT(report.entries, 0);
    }
    EXPECT_TRUE(api::check(api::load(model), good).ok());
    const api::CheckReport slip = api::check(api::load(model), dir + "/wrong.yaml");
    EXPECT_EQ(slip.differ, 1) << slip.text;
    EXPECT_NE(slip.text.find("M[1][1]: differs by"), std::string::npos) << slip.text;
}

TEST(LibraryApiErrors, a_model_error_is_located_as_the_program_prints_it) {
    const std::string model = test::source_dir() + "/tests/malformed/cycle.yaml";
    const auto program = test::run_command(test::eomgen_binary() + " derive " + quoted(model) + " 2>&1 >/dev/null", false);
    ASSERT_EQ(program.status, 2);
    try {
        api::derive(model);
        FAIL() << "no error";
    } catch (const api::Error& e) {
        EXPECT_TRUE(e.located());
        EXPECT_EQ(std::string(e.what()) + "\n", program.output);
    }
}

TEST(LibraryApiErrors, an_unknown_baked_parameter_is_an_error_of_the_output_not_located) {
    const api::Result r = api::derive("");
    api::CppOptions bad;
    bad.bake = {"no_such_parameter"};
    for (auto emit : {api::cpp_header, api::c_header, api::python_module, api::stats}) {
        try {
            emit(r, bad);
            ADD_FAILURE() << "no error";
        } catch (const api::Error& e) {
            EXPECT_FALSE(e.located());
            EXPECT_NE(std::string(e.what()).find("no_such_parameter"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(api::matlab_file(r, "1bad"), api::Error);
}

}  // namespace
}  // namespace eomgen
