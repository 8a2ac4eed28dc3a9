// A user's own robot: what a CAD export or a datasheet gives (oblique axes, rpy
// placements, 6-8 significant digits, prismatic joints, fixed links, twists typed
// as 1.5707963268), run through the eomgen program as a user runs it: the default
// command and every output, each under a time limit, so that a hang fails the test
// instead of stalling the suite. The results are read back from the JSON and
// compared with Orocos KDL at random states.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "model/model.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/json_reader.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

using namespace eomgen;
namespace fs = std::filesystem;

namespace {

// Seconds one eomgen run may take here (a 7-joint chain with every output takes
// about 3 s on the 2-core reference machine); past it the run is killed (status 124).
constexpr int kRunLimit = 90;

test::CommandResult run_eomgen(const std::string& args) {
    return test::run_command("timeout " + std::to_string(kRunLimit) + " " + test::eomgen_binary() + " " + args);
}

// M, H, G and tau of the JSON at `json` against KDL (and the springs and damping
// against the model) at `states` random states.
void expect_json_agrees_with_kdl(const std::string& model_file, const std::string& json, int states) {
    const test::JsonResult r = test::read_json_result(test::read_file(json));
    const Model m = load_model(model_file);
    ASSERT_EQ(r.n, m.dof());
    const test::NumericModel nm(m);
    const test::KdlOracle kdl(nm);
    const int n = r.n;
    std::mt19937 rng(977);
    for (int s = 0; s < states; ++s) {
        const Eigen::VectorXd q = test::random_vector(rng, n, 3.0), qd = test::random_vector(rng, n, 2.0),
                              qdd = test::random_vector(rng, n, 2.0);
        const test::JsonValues values = test::evaluate(r, q, qd, qdd);
        const Eigen::MatrixXd &M = values.M, &C = values.C;
        const Eigen::VectorXd &H = values.H, &G = values.G, &D = values.D, &tau = values.tau;
        const Eigen::MatrixXd M_ref = kdl.mass_matrix(q);
        const Eigen::VectorXd H_ref = kdl.coriolis(q, qd), G_ref = kdl.gravity(q) + test::spring_forces(nm, q);
        ASSERT_TRUE(test::close(M, M_ref, 1e-9)) << model_file << ": M at state " << s;
        ASSERT_TRUE(test::close(H, H_ref, 1e-9)) << model_file << ": H at state " << s;
        ASSERT_TRUE(test::close(G, G_ref, 1e-9)) << model_file << ": G at state " << s;
        ASSERT_TRUE(test::close(C * qd, H_ref, 1e-9)) << model_file << ": C qd at state " << s;
        ASSERT_TRUE(test::close(tau, (kdl.inverse_dynamics(q, qd, qdd) + test::spring_forces(nm, q) + D).eval(), 1e-9))
            << model_file << ": tau at state " << s;
    }
}

// The default command, then every output at once, then each other method: exit 0
// within the limit, results equal to KDL's.
void check_user_model(const std::string& file) {
    SCOPED_TRACE(file);
    const std::string dir = test::make_temp_dir("eomgen-cad");
    const auto summary = run_eomgen("derive '" + file + "'");
    ASSERT_EQ(summary.status, 0) << summary.output;
    EXPECT_NE(summary.output.find("M11 = "), std::string::npos) << summary.output;
    EXPECT_NE(summary.output.find("G1 = "), std::string::npos) << summary.output;

    const std::string json = dir + "/r.json", hpp = dir + "/r.hpp", tex = dir + "/r.tex";
    const auto all = run_eomgen("derive '" + file + "' --json '" + json + "' --cpp '" + hpp + "' --latex '" + tex +
                            "' --stats");
    ASSERT_EQ(all.status, 0) << all.output;
    EXPECT_NE(all.output.find("inverse_dynamics: "), std::string::npos) << all.output;  // --stats
    EXPECT_NE(test::read_file(hpp).find("inverse_dynamics("), std::string::npos);
    EXPECT_NE(test::read_file(tex).find("\\end{document}"), std::string::npos);
    expect_json_agrees_with_kdl(file, json, 20);

    const std::string ne = dir + "/ne.json";
    const auto newton_euler = run_eomgen("derive '" + file + "' -q --method newton-euler --json '" + ne + "'");
    ASSERT_EQ(newton_euler.status, 0) << newton_euler.output;
    expect_json_agrees_with_kdl(file, ne, 20);

    const auto both = run_eomgen("derive '" + file + "' -q --method both");
    ASSERT_EQ(both.status, 0) << both.output;
    EXPECT_NE(both.output.find("the methods agree"), std::string::npos) << both.output;
    fs::remove_all(dir);
}

std::string write_model(const std::string& dir, const std::string& name, const std::string& yaml) {
    const std::string file = dir + "/" + name + ".yaml";
    std::ofstream(file) << yaml;
    return file;
}

// Random CAD chains of 6 and 7 joints from `seed` (one test per seed, so that CTest
// runs them side by side).
void check_random_cad_chains(unsigned seed) {
    const std::string dir = test::make_temp_dir("eomgen-cad-models");
    for (int n : {6, 7})
        check_user_model(write_model(dir, "cad" + std::to_string(seed) + "_" + std::to_string(n),
                                     test::random_cad_chain_yaml(seed, n)));
    fs::remove_all(dir);
}

}  // namespace

TEST(CheckCadModels, RandomChains6And7JointsNumericSeed1) { check_random_cad_chains(1); }

TEST(CheckCadModels, RandomChains6And7JointsNumericSeed2) { check_random_cad_chains(2); }

TEST(CheckCadModels, RandomChain6JointsSymbolicInertialParameters) {
    const std::string dir = test::make_temp_dir("eomgen-cad-models");
    check_user_model(write_model(dir, "cad_symbolic", test::random_cad_chain_yaml(3, 6, test::CadInertia::Symbolic)));
    fs::remove_all(dir);
}

// Small enough for the closed form (4 joints), too generic for it to stay small:
// the derivation must fall back to shared results, not fail.
TEST(CheckCadModels, RandomChain4Joints) {
    const std::string dir = test::make_temp_dir("eomgen-cad-models");
    check_user_model(write_model(dir, "cad4", test::random_cad_chain_yaml(4, 4)));
    fs::remove_all(dir);
}

// Datasheet decimals for pi/2: a warning at the value, then the derivation goes on;
// the literal Lagrange steps agree with the structured result up to round-off.
TEST(CheckCadModels, DatasheetRightAnglesThroughEveryMethod) {
    for (const std::string f : {"mdh4_datasheet.yaml", "dh4_datasheet.yaml", "puma_datasheet.yaml"}) {
        const std::string file = test::source_dir() + "/tests/datasheet/" + f;
        const auto run = run_eomgen("derive '" + file + "' -q");
        ASSERT_EQ(run.status, 0) << run.output;
        EXPECT_NE(run.output.find(file + ":25:"), std::string::npos) << run.output;  // FILE:LINE:COL
        EXPECT_NE(run.output.find(" warning: -1.5707963268 is within 5.1e-12 of -pi/2; write '-pi/2'"),
                  std::string::npos)
            << run.output;
        check_user_model(file);
    }
}

// The exact data of the same arm (pi/2 written as such) still compare exactly.
TEST(CheckCadModels, DatasheetArmWrittenExactlyHasNoWarning) {
    const std::string dir = test::make_temp_dir("eomgen-cad-models");
    std::string yaml = test::read_file(test::source_dir() + "/tests/datasheet/mdh4_datasheet.yaml");
    for (size_t at = yaml.find("1.5707963268"); at != std::string::npos; at = yaml.find("1.5707963268"))
        yaml.replace(at, 12, "pi/2");
    const std::string file = write_model(dir, "mdh4_exact", yaml);
    const auto run = run_eomgen("derive '" + file + "'");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("M11 = "), std::string::npos);
    fs::remove_all(dir);
}

// --linearize on a large shared result: numbers at the defaults, no symbolic
// determinant, within the limit. Without gravity and with a spring on every joint,
// q = 0 is an equilibrium with K = diag(k) and M0 positive definite: seven finite
// positive frequencies.
TEST(CheckCadModels, LinearizeA7JointChain) {
    const std::string dir = test::make_temp_dir("eomgen-cad-models");
    std::string yaml = test::random_cad_chain_yaml(5, 7);
    const size_t g = yaml.find("gravity: [0, 0, -9.80665]");
    ASSERT_NE(g, std::string::npos);
    yaml.replace(g, 25, "gravity: [0, 0, 0]");
    int springs = 0;
    for (const std::string type : {"type: revolute", "type: prismatic"})
        for (size_t at = yaml.find(type); at != std::string::npos; at = yaml.find(type, at + 1), ++springs)
            yaml.insert(at + type.size(), ", spring: {stiffness: 50, rest: 0}");
    ASSERT_EQ(springs, 7);
    const std::string file = write_model(dir, "cad7_sprung", yaml);
    const auto run = run_eomgen("derive '" + file + "' --linearize");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("(M0, D0 and K at the parameters' defaults)"), std::string::npos) << run.output;
    const std::string numeric = run.output.substr(run.output.find("at the defaults:"));
    size_t frequencies = 0;
    for (size_t at = numeric.find("rad/s"); at != std::string::npos; at = numeric.find("rad/s", at + 1)) ++frequencies;
    EXPECT_EQ(frequencies, 7u) << numeric;
    EXPECT_EQ(numeric.find("inf"), std::string::npos) << numeric;
    EXPECT_EQ(numeric.find("nan"), std::string::npos) << numeric;
    EXPECT_EQ(numeric.find("unstable"), std::string::npos) << numeric;
    // A parameter without a value: a clear error (the shared results are evaluated at
    // the defaults), exit 2, instead of a walk over the unevaluated graph.
    std::string no_value = test::random_cad_chain_yaml(3, 7, test::CadInertia::Symbolic);
    const size_t m1 = no_value.find("\n  m1: ");
    ASSERT_NE(m1, std::string::npos);
    no_value.replace(m1, no_value.find('\n', m1 + 1) - m1, "\n  m1: {doc: 'mass of part 1, unknown'}");
    const auto missing = run_eomgen("derive '" + write_model(dir, "cad7_no_value", no_value) + "' -q --linearize");
    EXPECT_EQ(missing.status, 2) << missing.output;
    EXPECT_NE(missing.output.find("m1 has none"), std::string::npos) << missing.output;
    // With gravity, q = 0 is not an equilibrium: a clear error, exit 2.
    const auto with_gravity = run_eomgen("derive '" + write_model(dir, "cad7", test::random_cad_chain_yaml(5, 7)) +
                                         "' -q --linearize");
    EXPECT_EQ(with_gravity.status, 2) << with_gravity.output;
    EXPECT_NE(with_gravity.output.find("is not an equilibrium"), std::string::npos) << with_gravity.output;
    fs::remove_all(dir);
}
