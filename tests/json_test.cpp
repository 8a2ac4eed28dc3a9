// The JSON result (docs/json-format.md) read back as another program would: every
// expression parsed from its string (GiNaC syntax), the "subexpressions"
// substituted in order, the "parameters" as values, then evaluated at random
// states and compared with the independent numeric Newton–Euler.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "model/model.hpp"
#include "simplification/evaluator.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/json_reader.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

using namespace eomgen;
namespace fs = std::filesystem;

namespace {

void check_against_rne(const std::string& model_file, const std::string& extra_options, int states) {
    const std::string out = test::make_temp_dir("eomgen-json-test") + "/result.json";
    const auto run = test::run_command(test::eomgen_binary() + " derive '" + model_file + "' -q --json '" + out + "' " +
                                       extra_options);
    ASSERT_EQ(run.status, 0) << run.output;
    const test::JsonResult r = test::read_json_result(test::read_file(out));
    const Model m = load_model(model_file);
    ASSERT_EQ(r.n, m.dof());
    const test::NumericModel nm(m);
    const int n = r.n;
    std::mt19937 rng(4321);
    for (int s = 0; s < states; ++s) {
        const Eigen::VectorXd q = test::random_vector(rng, n, 3.0), qd = test::random_vector(rng, n, 2.0),
                              qdd = test::random_vector(rng, n, 2.0);
        const test::JsonValues values = test::evaluate(r, q, qd, qdd);
        const Eigen::MatrixXd &M = values.M, &C = values.C;
        const Eigen::VectorXd &H = values.H, &G = values.G, &D = values.D, &tau = values.tau;
        const double T = values.T, V = values.V;
        const Eigen::MatrixXd M_ref = test::mass_matrix(nm, q);
        const Eigen::VectorXd H_ref = test::bias(nm, q, qd);
        const Eigen::VectorXd G_ref = test::gravity(nm, q) + test::spring_forces(nm, q);
        ASSERT_TRUE(test::close(M, M_ref, 1e-9)) << model_file << " M at state " << s;
        ASSERT_TRUE(test::close(H, H_ref, 1e-9)) << model_file << " H at state " << s;
        ASSERT_TRUE(test::close(G, G_ref, 1e-9)) << model_file << " G at state " << s;
        ASSERT_TRUE(test::close(C * qd, H_ref, 1e-9)) << model_file << " C qd at state " << s;
        // D from the model's own damping and friction values (support/numeric_rne), not
        // from the JSON under test: the oracle of tau shares nothing with the result.
        const Eigen::VectorXd D_ref = test::damping_forces(nm, qd) + test::friction_forces(nm, qd);
        ASSERT_TRUE(test::close(D, D_ref, 1e-9)) << model_file << " D at state " << s;
        ASSERT_TRUE(test::close(tau, (M_ref * qdd + H_ref + G_ref + D_ref).eval(), 1e-9)) << model_file << " tau";
        Eigen::MatrixXd a(1, 1), b(1, 1);
        a(0, 0) = T;
        b(0, 0) = test::kinetic_energy(nm, q, qd);
        ASSERT_TRUE(test::close(a, b, 1e-9)) << model_file << " T at state " << s;
        a(0, 0) = V - test::potential_energy(nm, Eigen::VectorXd::Zero(n));
        b(0, 0) = test::potential_energy(nm, q) - test::potential_energy(nm, Eigen::VectorXd::Zero(n));
        ASSERT_TRUE(test::close(a, b, 1e-9)) << model_file << " V at state " << s;
    }
    fs::remove_all(fs::path(out).parent_path());
}

std::vector<std::string> shipped_yaml_models() {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(test::source_dir() + "/models")) {
        const std::string p = e.path().string();
        if (e.path().extension() == ".yaml" && p.find(".expected.") == std::string::npos) files.push_back(p);
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST(CheckJson, ShippedModelsReadBackAgreeWithRne) {
    for (const auto& f : shipped_yaml_models()) {
        SCOPED_TRACE(f);
        check_against_rne(f, "", 100);
    }
}

TEST(CheckJson, NewtonEulerJsonAgreesAndListsReactions) {
    for (const std::string f : {"two_link_general.yaml", "puma560.yaml"}) {
        SCOPED_TRACE(f);
        check_against_rne(test::model_path(f), "--method newton-euler", 50);
        const std::string out = test::make_temp_dir("eomgen-json-ne") + "/r.json";
        ASSERT_EQ(test::run_command(test::eomgen_binary() + " derive '" + test::model_path(f) +
                                    "' -q --method newton-euler --json '" + out + "'")
                      .status,
                  0);
        const auto j = nlohmann::json::parse(test::read_file(out));
        const Model m = load_model(test::model_path(f));
        ASSERT_TRUE(j.contains("reactions"));
        EXPECT_EQ(j.at("reactions").size(), m.links.size());
        for (const auto& r : j.at("reactions")) {
            EXPECT_EQ(r.at("force").size(), 3u);
            EXPECT_EQ(r.at("moment").size(), 3u);
        }
        fs::remove_all(fs::path(out).parent_path());
    }
}

TEST(CheckJson, RandomChainsReadBackAgreeWithRne) {
    const std::string dir = test::make_temp_dir("eomgen-json-chains");
    for (unsigned seed = 31; seed <= 36; ++seed) {
        const std::string file = dir + "/chain" + std::to_string(seed) + ".yaml";
        std::ofstream(file) << test::random_chain_yaml(seed, 2 + static_cast<int>(seed % 5));
        SCOPED_TRACE(file);
        check_against_rne(file, "", 100);
    }
    fs::remove_all(dir);
}

// Same input, same bytes.
TEST(ExamJson, DeterministicOutput) {
    const std::string dir = test::make_temp_dir("eomgen-json-determinism");
    for (const std::string f : {"puma560.yaml", "two_link_planar.yaml"}) {
        std::string first;
        for (int k = 0; k < 2; ++k) {
            const std::string out = dir + "/" + std::to_string(k) + ".json";
            ASSERT_EQ(test::run_command(test::eomgen_binary() + " derive '" + test::model_path(f) + "' -q --json '" +
                                        out + "'")
                          .status,
                      0);
            if (k == 0)
                first = test::read_file(out);
            else
                EXPECT_EQ(test::read_file(out), first) << f;
        }
    }
    fs::remove_all(dir);
}
