// eomgen simulate (issue 6): trajectory profiles, open-loop replay of
// inverse-dynamics torques (lecture 2's demo), drift under noise and parameter
// mismatch against PD and computed-torque control, energy of free motion, the CSV
// and PNG outputs and usage errors.
//
// Every run shares one cache of compiled model dynamics under the build tree, so
// a model's header is compiled once (a few seconds) for the whole suite.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/lagrange.hpp"
#include "emitters/cpp_emitter.hpp"
#include "model/model.hpp"
#include "simulation/compiled_dynamics.hpp"
#include "simulation/tape_dynamics.hpp"
#include "simulation/trajectory.hpp"
#include "support/compare.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/run_csv.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using test::run_command;

std::string cache_dir() {
    const std::string bin = test::eomgen_binary();
    return bin.substr(0, bin.find_last_of('/')) + "/simulate_test_cache";
}

const std::string kTight = " --rtol 1e-10 --atol 1e-12";

// eomgen simulate MODEL ARGS (with the shared cache); stdout and stderr merged.
test::CommandResult simulate(const std::string& model, const std::string& args) {
    return run_command(test::eomgen_binary() + " simulate " + model + " --cache-dir " + cache_dir() + " " + args);
}

std::string lecture_model() { return test::model_path("two_link_general.yaml"); }
std::string damped_model() { return test::source_dir() + "/tests/simulate/two_link_damped.yaml"; }

// The number after "max tracking error: " in the summary.
double tracking_error(const test::CommandResult& r) {
    const std::string key = "max tracking error: ";
    const auto at = r.output.find(key);
    if (at == std::string::npos) {
        ADD_FAILURE() << "no tracking error in:\n" << r.output;
        return NAN;
    }
    return std::stod(r.output.substr(at + key.size()));
}

using test::read_csv;
using test::Table;

// ---- trajectory profiles (exam_: known boundary values) ----

TEST(SimulateTrajectory, ExamCubicMeetsItsBoundaryConditions) {
    const JointTrajectory c(Profile::Cubic, {{0.0, 0.0}, {M_PI / 2, 5 * M_PI / 6}}, {0, 10});
    double q[2], qd[2], qdd[2];
    c.evaluate(0, q, qd, qdd);
    EXPECT_EQ(q[0], 0);
    EXPECT_EQ(qd[1], 0);
    c.evaluate(10, q, qd, qdd);
    EXPECT_NEAR(q[1], 5 * M_PI / 6, 1e-14);
    c.evaluate(5, q, qd, qdd);  // the cubic's midpoint: half way, speed 3Δ/(2T), no acceleration
    EXPECT_NEAR(q[0], M_PI / 4, 1e-14);
    EXPECT_NEAR(qd[0], 1.5 * (M_PI / 2) / 10, 1e-14);
    EXPECT_NEAR(qdd[0], 0, 1e-14);
}

TEST(SimulateTrajectory, ExamQuinticAndTrapezoidThroughViaPoints) {
    const std::vector<std::vector<double>> points = {{0.0}, {1.0}, {0.5}};
    const JointTrajectory quintic(Profile::Quintic, points, {0, 4, 10});
    const JointTrajectory trapezoid(Profile::Trapezoid, points, {0, 4, 10}, 1.5);
    double q, qd, qdd;
    for (const auto* p : {&quintic, &trapezoid}) {
        p->evaluate(4, &q, &qd, &qdd);
        EXPECT_NEAR(q, 1.0, 1e-14);
        EXPECT_NEAR(qd, 0.0, 1e-14);  // the slope changes sign at the via point
        p->evaluate(10, &q, &qd, &qdd);
        EXPECT_NEAR(q, 0.5, 1e-14);
        EXPECT_EQ(qd, 0.0);
    }
    quintic.evaluate(4, &q, &qd, &qdd);
    EXPECT_NEAR(qdd, 0.0, 1e-12);
    trapezoid.evaluate(2, &q, &qd, &qdd);  // cruising at 1.5 x the mean speed 1/4
    EXPECT_NEAR(qd, 0.375, 1e-14);
    EXPECT_NEAR(qdd, 0.0, 1e-14);
    EXPECT_EQ(trapezoid.breakpoints().size(), 7u);  // 3 pieces per segment and the end
}

// ---- lecture 2's demo ----

// Lecture 2 runs its demo in MATLAB, where a rigidBodyTree's gravity defaults to
// zero: the arm moves in a plane without gravity in it (g = 0 here). Exact
// inverse-dynamics torques replayed open loop then track the plan to round-off.
TEST(Simulate, ExamLectureCasesTrackOpenLoop) {
    for (const std::string to : {"pi/2, pi/2", "5*pi/3, 5*pi/6", "3*pi/4, pi/2"}) {
        const auto r = simulate(lecture_model(), "--to '" + to + "' --duration 10 --profile cubic --set g=0" + kTight);
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_LT(tracking_error(r), 1e-6) << to << "\n" << r.output;
    }
}

TEST(Simulate, ExamQuinticAndTrapezoidWithViaPointsTrackOpenLoop) {
    for (const std::string profile : {"quintic", "trapezoid"}) {
        const auto r = simulate(lecture_model(), "--to 'pi/2, pi/2' --via 'pi/4, -pi/6; pi/3, pi/4' --via-times '3, 6'"
                                                 " --profile " + profile + " --set g=0" + kTight);
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_LT(tracking_error(r), 1e-6) << profile << "\n" << r.output;
    }
}

// With gravity in the plane the goals are inverted poses: the open loop is
// unstable and round-off alone (1e-16) grows past 0.1 rad in 10 s, while computed
// torque with the exact model holds the plan.
TEST(Simulate, CheckGravityMakesTheOpenLoopUnstableAndFeedbackHolds) {
    const auto open = simulate(lecture_model(), "--to 'pi/2, pi/2'" + kTight);
    ASSERT_EQ(open.status, 0) << open.output;
    EXPECT_GT(tracking_error(open), 0.1) << open.output;
    const auto ct = simulate(lecture_model(), "--to 'pi/2, pi/2' --controller computed-torque" + kTight);
    ASSERT_EQ(ct.status, 0) << ct.output;
    EXPECT_LT(tracking_error(ct), 1e-6) << ct.output;
}

TEST(Simulate, CheckNoiseAndMismatchDriftOpenLoopWhileFeedbackHolds) {
    for (const std::string disturbance : {"--noise 0.5 --seed 7", "--mismatch m1=0.8,m2=1.3,I2=1.3"}) {
        const std::string base = "--to 'pi/2, pi/2' --set g=0 " + disturbance + kTight;
        const auto open = simulate(lecture_model(), base);
        ASSERT_EQ(open.status, 0) << open.output;
        EXPECT_GT(tracking_error(open), 0.1) << disturbance << "\n" << open.output;
        for (const std::string controller : {"pd", "computed-torque"}) {
            const auto held = simulate(lecture_model(), base + " --controller " + controller + " --gains 100,20");
            ASSERT_EQ(held.status, 0) << held.output;
            EXPECT_LT(tracking_error(held), 0.05) << disturbance << ", " << controller << "\n" << held.output;
        }
    }
}

// ---- energy ----

TEST(Simulate, CheckFreeMotionConservesEnergy) {
    const std::string dir = test::make_temp_dir("simulate_free");
    const auto r = simulate(lecture_model(), "--free --from 'pi/3, 0' --qd0 '0, 1' --duration 10 --out " + dir +
                                                 "/free.csv" + kTight);
    ASSERT_EQ(r.status, 0) << r.output;
    const Table t = read_csv(dir + "/free.csv");
    const size_t T = t.column("T"), V = t.column("V");
    const double E0 = t.rows.front()[T] + t.rows.front()[V];
    double drift = 0, max_T = 0;
    for (const auto& row : t.rows) {
        drift = test::worst_of(drift, std::abs(row[T] + row[V] - E0));  // a NaN row makes it +inf
        max_T = test::worst_of(max_T, row[T]);
    }
    EXPECT_GT(max_T, 1.0);  // it did move
    EXPECT_LT(drift / std::abs(E0), 1e-8) << "E0 = " << E0 << ", drift = " << drift;
}

TEST(Simulate, CheckDampedFreeMotionLosesEnergyMonotonically) {
    const std::string dir = test::make_temp_dir("simulate_damped");
    const auto r = simulate(damped_model(), "--free --from 'pi/3, 0' --out " + dir + "/damped.csv" + kTight);
    ASSERT_EQ(r.status, 0) << r.output;
    const Table t = read_csv(dir + "/damped.csv");
    const size_t T = t.column("T"), V = t.column("V");
    const double E0 = t.rows.front()[T] + t.rows.front()[V];
    double previous = E0;
    for (size_t k = 1; k < t.rows.size(); ++k) {
        const double E = t.rows[k][T] + t.rows[k][V];
        ASSERT_LE(E, previous + 1e-12 * std::abs(E0)) << "energy rose at t = " << t.rows[k][0];
        previous = E;
    }
    EXPECT_LT(previous, E0 - 1.0);  // and it lost a good part of it
}

// ---- outputs ----

TEST(Simulate, ExamCsvHeaderRowsAndPng) {
    const std::string dir = test::make_temp_dir("simulate_out");
    const auto r = simulate(lecture_model(), "--to 'pi/2, pi/2' --duration 2 --rate 50 --out " + dir + "/run.csv --plot " +
                                                 dir + "/run.png");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream csv(dir + "/run.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header,
              "t,theta1,theta2,theta1_dot,theta2_dot,theta1_ddot,theta2_ddot,tau_theta1,tau_theta2,theta1_ref,"
              "theta2_ref,T,V");
    const Table t = read_csv(dir + "/run.csv");
    EXPECT_EQ(t.rows.size(), 101u);  // 2 s at 50 Hz, both ends
    EXPECT_DOUBLE_EQ(t.rows.back()[0], 2.0);
    EXPECT_NEAR(t.rows.back()[t.column("theta1_ref")], M_PI / 2, 1e-12);

    std::ifstream png(dir + "/run.png", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 24u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(bytes.substr(12, 4), "IHDR");
    auto be32 = [&](size_t at) {
        return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
               (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
               (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
               static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
    };
    EXPECT_GE(be32(16), 800u);  // width
    EXPECT_GE(be32(20), 600u);  // height
    // A blank image of this size compresses to a few hundred bytes; curves, labels
    // and titles take tens of kilobytes.
    EXPECT_GT(bytes.size(), 10000u);
}

// The Evaluator tape (the fallback without a compiler) and the compiled generated
// code are the same dynamics: inverse and forward dynamics and both energies agree at
// random states, at the defaults and at perturbed parameters, to round-off (the damped
// model has D; rotors and friction in generated code: cpp_emitter_check.gripper). Then
// the CLI's tape run tracks the plan like the compiled one.
TEST(Simulate, CheckTapeFallbackAgreesWithCompiled) {
    // The models the other tests simulate, so that the compiled libraries come from the
    // shared cache (the same namespace and header as `eomgen simulate`).
    for (const std::string& path : {lecture_model(), damped_model()}) {
        SCOPED_TRACE(path);
        const Model model = load_model(path);
        CodeOptions code;
        code.namespace_name = "eom::simulated";
        const CodePlan inputs = plan_code(model, derive_lagrange(model), code);
        std::vector<std::string> names;
        std::vector<double> defaults;
        for (const auto& p : inputs.model.parameters) {
            names.push_back(p.name);
            ASSERT_TRUE(p.value.has_value()) << p.name;
            defaults.push_back(*p.value);
        }
        const auto compiled = load_compiled_dynamics(emit_cpp(inputs).text, "eom::simulated", model.dof(), names,
                                                     cache_dir());
        const TapeDynamics tape(inputs.model, inputs.lagrange);
        ASSERT_EQ(tape.dof(), compiled->dof());
        ASSERT_EQ(tape.parameter_count(), compiled->parameter_count());
        const int n = model.dof();
        std::mt19937 rng(2718);
        for (int k = 0; k < 200; ++k) {
            SCOPED_TRACE("state " + std::to_string(k));
            std::vector<double> p = defaults;
            if (k % 2)  // every other state at perturbed parameters: the values are really used
                for (double& v : p) v *= test::uniform(rng, 0.8, 1.2);
            const Eigen::VectorXd q = test::random_vector(rng, n, 1.5), qd = test::random_vector(rng, n, 2.0),
                                  qdd = test::random_vector(rng, n, 3.0);
            Eigen::VectorXd tau_t(n), tau_c(n), qdd_t(n), qdd_c(n);
            tape.inverse_dynamics(q.data(), qd.data(), qdd.data(), p.data(), tau_t.data());
            compiled->inverse_dynamics(q.data(), qd.data(), qdd.data(), p.data(), tau_c.data());
            ASSERT_LT(test::rel_err(tau_t, tau_c), 1e-11) << "tau: tape " << tau_t.transpose() << ", compiled "
                                                          << tau_c.transpose();
            ASSERT_GT(tau_c.norm(), 0.0);
            tape.forward_dynamics(q.data(), qd.data(), tau_c.data(), p.data(), qdd_t.data());
            compiled->forward_dynamics(q.data(), qd.data(), tau_c.data(), p.data(), qdd_c.data());
            ASSERT_LT(test::rel_err(qdd_t, qdd_c), 1e-9) << "forward dynamics";
            ASSERT_LT(test::rel_err(qdd_c, qdd), 1e-8) << "forward(inverse(qdd)) = qdd";
            ASSERT_LT(test::rel_err(tape.kinetic_energy(q.data(), qd.data(), p.data()),
                                    compiled->kinetic_energy(q.data(), qd.data(), p.data())),
                      1e-11)
                << "T";
            ASSERT_LT(test::rel_err(tape.potential_energy(q.data(), p.data()),
                                    compiled->potential_energy(q.data(), p.data())),
                      1e-11)
                << "V";
        }
    }
    const auto r = simulate(lecture_model(), "--to '5*pi/3, 5*pi/6' --set g=0 --evaluator tape" + kTight);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Evaluator tape"), std::string::npos) << r.output;
    EXPECT_LT(tracking_error(r), 1e-6) << r.output;
}

TEST(Simulate, ExamBadOptionsExitTwoAndWriteNothing) {
    const std::string dir = test::make_temp_dir("simulate_bad");
    const std::string out = " --out " + dir + "/run.csv";
    for (const std::string args :
         {"--to 'pi/2'", "--to 'pi/2, nonsense'", "--to 'pi/2, (1'", "", "--to 'pi/2, pi/2' --profile sextic",
          "--to 'pi/2, pi/2' --controller magic", "--to 'pi/2, pi/2' --gains 1,2,3 --controller pd",
          "--to 'pi/2, pi/2' --gains 1,2", "--to '1, 1' --mismatch nosuch=2", "--to '1, 1' --mismatch m1",
          "--to '1, 1' --duration 0", "--to '1, 1' --duration -3", "--to '1, 1' --rtol 0", "--free --to '1, 1'",
          "--to '1, 1' --via '0.5, 0.5' --via-times 11", "--to '1, 1' --via-times 3", "--to '1, 1' --rate 0",
          "--to '1, 1' --noise -1", "--to '1, 1' --profile trapezoid --cruise 3"}) {
        const auto r = simulate(lecture_model(), args + out);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
        EXPECT_FALSE(r.output.empty()) << args;  // a message saying what is wrong
    }
    const auto missing = simulate(dir + "/no_such_model.yaml", "--to '1, 1'" + out);
    EXPECT_EQ(missing.status, 2) << missing.output;
    EXPECT_FALSE(std::ifstream(dir + "/run.csv").good());
}

}  // namespace
}  // namespace eomgen
