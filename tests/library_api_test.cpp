// The library's API (include/eomgen/) is what the program runs: every output that
// `eomgen derive` writes (C++, C, Python, MATLAB, JSON, LaTeX, PDF, HTML, the summary,
// the methods' agreement, --stats) is built here through the API alone and must be
// the program's bytes, for models and options that reach every part of it (the
// regressor and its adaptive form, a linearization, both methods, baked parameters
// and a namespace, URDF with a lock, a model with warnings, lecture-form simplification). And the API's errors:
// located ones where the program prints FILE:LINE:COL. And `eomgen check`, `eomgen
// simulate` and `eomgen identify` as api::check, api::simulate and api::identify.
#include <gtest/gtest.h>

#include <algorithm>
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

TEST_P(LibraryApi, EveryOutputIsTheProgramsBytes) {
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
TEST(LibraryApiCheck, TheReportIsThePrograms) {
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

// The integration's wall time, which differs from run to run.
std::string without_wall_time(const std::string& report) {
    return std::regex_replace(report, std::regex("evaluations, [0-9.]+ s"), "evaluations, T s");
}

// `eomgen simulate` is api::simulate: the same CSV and report, for a planned run with
// feedback, via points and torque noise and for a free run; the same error for an
// option that does not fit.
TEST(LibraryApiSimulate, TheRunIsThePrograms) {
    const std::string model = test::model_path("two_link_general.yaml");
    const std::string dir = test::make_temp_dir("library_api_simulate");
    struct Run {
        std::string flags;
        api::SimulateOptions options;
    };
    api::SimulateOptions planned;
    planned.to = "pi/2, pi/2";
    planned.via = "0.3,0.2; 0.5,0.9";
    planned.via_times = "0.5,1.2";
    planned.duration = 2;
    planned.profile = "quintic";
    planned.controller = "pd";
    planned.gains = "50";
    planned.noise = 0.01;
    planned.evaluator = api::SimulateOptions::Evaluator::Tape;
    api::SimulateOptions free;
    free.free = true;
    free.from = "0.3, -0.2";
    free.qd0 = "0, 1";
    free.duration = 1;
    free.damping_free = true;
    free.evaluator = api::SimulateOptions::Evaluator::Tape;
    const std::vector<Run> runs = {
        {"--to 'pi/2, pi/2' --via '0.3,0.2; 0.5,0.9' --via-times 0.5,1.2 --duration 2 --profile quintic "
         "--controller pd --gains 50 --noise 0.01 --evaluator tape",
         planned},
        {"--free --from '0.3, -0.2' --qd0 '0, 1' --duration 1 --damping-free --evaluator tape", free}};
    for (const Run& run : runs) {
        const std::string csv = dir + "/run.csv";
        const auto program = test::run_command(
            test::eomgen_binary() + " simulate " + quoted(model) + " " + run.flags + " --out " + quoted(csv), false);
        ASSERT_EQ(program.status, 0) << run.flags;
        const api::SimulationReport report = api::simulate(api::load(model), run.options);
        EXPECT_EQ(without_wall_time(report.text), without_wall_time(program.output)) << run.flags;
        EXPECT_EQ(report.csv, test::read_file(csv)) << run.flags;
        EXPECT_TRUE(report.png.empty());
        EXPECT_GT(report.samples, 100);
        EXPECT_LT(report.max_energy_drift, 1e-6) << run.flags;
    }
    const auto program = test::run_command(test::eomgen_binary() + " simulate " + quoted(model) +
                                               " --to 1,1 --via 0.3,0.2 --via-times 0.5,1.2 2>&1 >/dev/null",
                                           false);
    api::SimulateOptions bad = planned;  // two times for one via point
    bad.via = "0.3,0.2";
    try {
        api::simulate(api::load(model), bad);
        FAIL() << "no error";
    } catch (const api::Error& e) {
        EXPECT_FALSE(e.located());
        EXPECT_EQ("eomgen: error: " + std::string(e.what()) + "\n", program.output);
    }
}

// `eomgen identify` is api::identify: the same summary and JSON for data the program
// simulated (with and without weights), and the same "not identifiable" message and
// exit status for data in which nothing moves.
TEST(LibraryApiIdentify, TheEstimateIsThePrograms) {
    const std::string model = test::model_path("two_link_planar.yaml");
    const std::string dir = test::make_temp_dir("library_api_identify");
    const std::string data = dir + "/run.csv", still = dir + "/still.csv";
    ASSERT_EQ(test::run_command(test::eomgen_binary() + " simulate " + quoted(model) +
                                " --via '1, -1; -0.5, 2' --to '0.3, -0.7' --duration 3 --noise 0.01 -q --evaluator tape "
                                "--out " + quoted(data))
                  .status,
              0);
    {
        // The same header, nothing moving and no torque.
        const std::string run = test::read_file(data);
        std::ofstream out(still);
        out << run.substr(0, run.find('\n') + 1);
        const size_t columns = static_cast<size_t>(std::count(run.begin(), run.begin() + run.find('\n'), ',')) + 1;
        for (int k = 0; k < 50; ++k) {
            out << 0.01 * k;
            for (size_t c = 1; c < columns; ++c) out << ",0";
            out << "\n";
        }
    }
    api::IdentifyOptions weighted;
    weighted.weights = "1, 2";
    for (const auto& [flags, options] : std::vector<std::pair<std::string, api::IdentifyOptions>>{
             {"", {}}, {"--weights '1, 2'", weighted}}) {
        const std::string json = dir + "/id.json";
        const auto program = test::run_command(test::eomgen_binary() + " identify " + quoted(model) + " " +
                                                   quoted(data) + " " + flags + " --json " + quoted(json),
                                               false);
        ASSERT_EQ(program.status, 0) << flags;
        const api::IdentifyReport report = api::identify(api::load(model), data, options);
        EXPECT_TRUE(report.identified);
        EXPECT_EQ(report.text, program.output) << flags;
        EXPECT_EQ(report.json, test::read_file(json)) << flags;
        ASSERT_EQ(report.base_parameters.size(), 6u);
        EXPECT_EQ(report.base_parameters[5], "Izz2");
        EXPECT_NEAR(report.estimate[5], 1.0 / 3.0, 1e-3);  // the model's Izz2, through torque noise of 0.01
        EXPECT_EQ(report.samples, 301);
    }
    const auto program = test::run_command(
        test::eomgen_binary() + " identify " + quoted(model) + " " + quoted(still) + " 2>&1 >/dev/null", false);
    EXPECT_EQ(program.status, 1);
    const api::IdentifyReport none = api::identify(api::load(model), still);
    EXPECT_FALSE(none.identified);
    EXPECT_EQ(none.text, program.output);
    EXPECT_TRUE(none.json.empty());
}

TEST(LibraryApiErrors, AModelErrorIsLocatedAsTheProgramPrintsIt) {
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

TEST(LibraryApiErrors, AnUnknownBakedParameterIsAnErrorOfTheOutputNotLocated) {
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
