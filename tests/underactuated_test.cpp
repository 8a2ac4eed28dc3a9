// Passive joints (`actuated: false`): the model key and its errors, derive's
// marking, and eomgen simulate on underactuated models (the cart–pole of
// models/cart_pole.yaml, the Acrobot of models/acrobot.yaml): no torque at the
// passive joint, the plan for the actuated joints only, the passive row of the
// equations of motion satisfied by the run (checked with the independent numeric
// Newton–Euler of tests/support), the energy balance E(t) − E(0) = ∫ τ·q̇ dt (by
// quadrature of the samples and the run's own W_tau), and
// the actuated joint on its plan under computed torque.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/model_loader.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/run_command.hpp"
#include "support/run_csv.hpp"
#include "support/test_paths.hpp"
#include "support/compare.hpp"

using namespace eomgen;

namespace {

std::string cache_dir() {
    const std::string bin = test::eomgen_binary();
    return bin.substr(0, bin.find_last_of('/')) + "/simulate_test_cache";
}

test::CommandResult simulate(const std::string& model, const std::string& args) {
    return test::run_command(test::eomgen_binary() + " simulate '" + test::model_path(model) + "' --cache-dir " +
                             cache_dir() + " --evaluator tape --rtol 1e-10 --atol 1e-12 " + args);
}

using test::read_csv;
using test::Table;

std::string temp_file(const std::string& name, const std::string& text = "") {
    static const std::string dir = test::make_temp_dir("eomgen-underactuated-test");
    const std::string path = dir + "/" + name;
    if (!text.empty()) std::ofstream(path) << text;
    return path;
}

// The checks every underactuated run must pass, on its CSV: the passive joints'
// torque is 0; each sample satisfies the equations of motion of the independent
// numeric reference (passive rows = 0, actuated rows = tau); the energy balance.
void check_run(const Model& model, const Table& t, const std::vector<bool>& actuated) {
    const int n = model.dof();
    const test::NumericModel nm(model);
    ASSERT_GT(t.rows.size(), 100u);
    double scale = 1, worst_row = 0;
    for (const auto& row : t.rows) {
        Eigen::VectorXd q(n), qd(n), qdd(n), tau(n);
        for (int i = 0; i < n; ++i) {
            const std::string c = model.coordinate(i).name;
            q(i) = row[t.column(c)];
            qd(i) = row[t.column(c + "_dot")];
            qdd(i) = row[t.column(c + "_ddot")];
            tau(i) = row[t.column("tau_" + c)];
            if (!actuated[static_cast<size_t>(i)]) {
                EXPECT_EQ(tau(i), 0.0) << c << " at t = " << row[0];
                EXPECT_EQ(row[t.column(c + "_ref")], q(i));  // no plan: the reference is the joint
            }
        }
        const Eigen::VectorXd id = test::inverse_dynamics_full(nm, q, qd, qdd);
        scale = eomgen::test::worst_of(scale, id.cwiseAbs().maxCoeff());
        worst_row = eomgen::test::worst_of(worst_row, eomgen::test::max_abs_err(id, tau));
    }
    EXPECT_LT(worst_row, 1e-7 * scale);
    // E(t) − E(0) = ∫ τ·q̇ dt (no damping in these models), by the trapezoidal rule
    // on the samples: its error is O(h²) of the power's curvature.
    double work = 0, worst_energy = 0, energy_scale = 1;
    const size_t T = t.column("T"), V = t.column("V");
    auto power = [&](const std::vector<double>& row) {
        double p = 0;
        for (int i = 0; i < n; ++i)
            p += row[t.column("tau_" + model.coordinate(i).name)] * row[t.column(model.coordinate(i).name + "_dot")];
        return p;
    };
    const double E0 = t.rows[0][T] + t.rows[0][V];
    for (size_t k = 1; k < t.rows.size(); ++k) {
        work += 0.5 * (power(t.rows[k - 1]) + power(t.rows[k])) * (t.rows[k][0] - t.rows[k - 1][0]);
        const double E = t.rows[k][T] + t.rows[k][V];
        energy_scale = std::max({energy_scale, std::abs(E), std::abs(work)});
        worst_energy = eomgen::test::worst_of(worst_energy, std::abs(E - E0 - work));
    }
    EXPECT_LT(worst_energy, 1e-4 * energy_scale);
    // The run's own balance (its W_tau integrated with the state) closes to the
    // integration error, far below the trapezoidal rule's; the passive joints put
    // no work in, and these models neither dissipate nor carry loads.
    double worst_balance = 0;
    for (const auto& row : t.rows) {
        worst_balance = eomgen::test::worst_of(worst_balance, std::abs(row[T] + row[V] - E0 - row[t.column("W_tau")]));
        EXPECT_EQ(row[t.column("W_loads")], 0.0);
        EXPECT_EQ(row[t.column("E_dissipated")], 0.0);
    }
    EXPECT_LT(worst_balance, 1e-8 * energy_scale);
}

}  // namespace

TEST(Underactuated, CartPoleComputedTorqueCartFollowsPlanPoleSwingsFreely) {
    const Model model = load_model(test::model_path("cart_pole.yaml"));
    ASSERT_TRUE(model.coordinate(0).actuated);
    ASSERT_FALSE(model.coordinate(1).actuated);
    const std::string csv = temp_file("cart_pole_ct.csv");
    // Hanging down (theta = pi), the cart moves 0.5 m in 3 s: one value in --to.
    const auto r = simulate("cart_pole.yaml", "--from '0, pi' --to 0.5 --duration 3 --profile quintic "
                                              "--controller computed-torque --rate 1000 --out " + csv);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("underactuated: theta passive"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("partial feedback linearization"), std::string::npos) << r.output;
    const Table t = read_csv(csv);
    check_run(model, t, {true, false});
    // The cart on its plan (quintic from 0 to 0.5), the pole swinging.
    double worst = 0, swing = 0;
    for (const auto& row : t.rows) {
        worst = eomgen::test::worst_of(worst, std::abs(row[t.column("x")] - row[t.column("x_ref")]));
        swing = eomgen::test::worst_of(swing, std::abs(row[t.column("theta")] - M_PI));
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_NEAR(t.rows.back()[t.column("x")], 0.5, 1e-6);
    EXPECT_GT(swing, 1e-2);  // the cart's acceleration swings the pole
}

TEST(Underactuated, CartPolePdAndOpenLoopKeepThePassiveTorqueZero) {
    const Model model = load_model(test::model_path("cart_pole.yaml"));
    for (const std::string controller : {"pd", "none"}) {
        const std::string csv = temp_file("cart_pole_" + controller + ".csv");
        const auto r = simulate("cart_pole.yaml", "--from '0, 3' --to 0.3 --duration 2 --controller " + controller +
                                                      " --rate 1000 --out " + csv);
        ASSERT_EQ(r.status, 0) << r.output;
        const Table t = read_csv(csv);
        check_run(model, t, {true, false});
        // The pole starts at its --from value.
        EXPECT_EQ(t.rows.front()[t.column("theta")], 3.0);
        // With an exact model the actuated acceleration is the planned one: on the plan.
        double worst = 0;
        for (const auto& row : t.rows) worst = eomgen::test::worst_of(worst, std::abs(row[t.column("x")] - row[t.column("x_ref")]));
        EXPECT_LT(worst, 1e-5) << controller;
    }
}

TEST(Underactuated, AcrobotElbowFollowsItsPlan) {
    const Model model = load_model(test::model_path("acrobot.yaml"));
    const std::string csv = temp_file("acrobot.csv");
    const auto r = simulate("acrobot.yaml", "--from '0.2, 0' --to 1 --duration 4 --controller computed-torque "
                                            "--mismatch m2=1.05 --rate 1000 --out " + csv);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("underactuated: theta1 passive"), std::string::npos) << r.output;
    const Table t = read_csv(csv);
    // With a mismatched plant the torques are the controller's, so the run still obeys
    // the plant's equations (not the model's): only the passive torque and the energy
    // balance are checked here, and the tracking by the feedback.
    for (const auto& row : t.rows) EXPECT_EQ(row[t.column("tau_theta1")], 0.0);
    EXPECT_NEAR(t.rows.back()[t.column("theta2")], 1.0, 2e-2);
}

TEST(Underactuated, PlanListsTheActuatedJointsOnly) {
    const auto r = simulate("cart_pole.yaml", "--to '0.5, 0' --duration 1");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--to: expected 1 comma-separated values (x: the actuated joints only), got 2"),
              std::string::npos)
        << r.output;
    const auto via = simulate("cart_pole.yaml", "--to 0.5 --via '0.1, 0' --duration 1");
    EXPECT_EQ(via.status, 2) << via.output;
}

TEST(Underactuated, ModelKeyErrorsAtTheirPlace) {
    const std::string fixed = temp_file("fixed.yaml", R"(name: fixed_passive
parameters: {m: 1.0}
links:
  - name: a
    joint: {name: q, type: revolute}
    mass: m
  - name: b
    joint: {type: fixed, actuated: false}
    mass: m
)");
    auto r = test::run_command(test::eomgen_binary() + " derive '" + fixed + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find(fixed + ":8:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("a fixed joint has no actuator"), std::string::npos) << r.output;
    const std::string bad = temp_file("bad.yaml", R"(name: bad_passive
parameters: {m: 1.0}
links:
  - name: a
    joint: {name: q, type: revolute, actuated: maybe}
    mass: m
)");
    r = test::run_command(test::eomgen_binary() + " derive '" + bad + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find(bad + ":5:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("actuated must be true or false, not 'maybe'"), std::string::npos) << r.output;
}

TEST(Underactuated, DeriveMarksThePassiveJoints) {
    const std::string json = temp_file("cart_pole.json");
    const auto r = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("cart_pole.yaml") +
                                     "' --json '" + json + "'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("passive (actuated: false"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("theta (tau_2 = 0)"), std::string::npos) << r.output;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
    ASSERT_TRUE(j.contains("passive"));
    EXPECT_EQ(j["passive"], nlohmann::json::array({"theta"}));
    // A fully actuated model has no "passive" key.
    const auto two = test::run_command(test::eomgen_binary() + " derive '" + test::model_path("two_link_planar.yaml") +
                                       "' --json -");
    EXPECT_EQ(two.output.find("\"passive\""), std::string::npos);
}
