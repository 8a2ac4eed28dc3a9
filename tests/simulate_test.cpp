// eomgen simulate: trajectory profiles, open-loop replay of
// inverse-dynamics torques (lecture 2's demo), drift under noise and parameter
// mismatch against PD and computed-torque control, energy of free motion, the
// energy balance net of the work of torques and loads and of what damping and
// friction dissipated, the CSV and PNG outputs, the summary table and
// usage errors.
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
#include "simulation/integrator.hpp"
#include "simulation/simulation.hpp"
#include "simulation/summary_table.hpp"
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
std::string pendulum_model() { return test::source_dir() + "/tests/simulate/pendulum_damped.yaml"; }
std::string loads_model() { return test::source_dir() + "/tests/loads/two_link_tip_force.yaml"; }

// The number right after `key` in the summary (NaN, and a failure, without one).
double summary_number(const test::CommandResult& r, const std::string& key) {
    const auto at = r.output.find(key);
    if (at == std::string::npos) {
        ADD_FAILURE() << "no '" << key << "' in:\n" << r.output;
        return NAN;
    }
    return std::stod(r.output.substr(at + key.size()));
}
const std::string kChange = "max |E - E(0)| = ";
const std::string kDrift = " + E_dissipated| = ";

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

// ---- the energy balance: E(t) − E(0) = W_tau + W_loads − E_dissipated ----

// max over the rows of |T + V − E(0) − W_tau − W_loads + E_dissipated|, from the
// CSV's columns alone.
double csv_drift(const Table& t) {
    const size_t T = t.column("T"), V = t.column("V"), w = t.column("W_tau"), wq = t.column("W_loads"),
                 d = t.column("E_dissipated");
    const double E0 = t.rows.front()[T] + t.rows.front()[V];
    double worst = 0;
    for (const auto& row : t.rows) worst = test::worst_of(worst, std::abs(row[T] + row[V] - E0 - row[w] - row[wq] + row[d]));
    return worst;
}

// The largest of |W_tau|, |W_loads| and E_dissipated over the run: the energy exchanged.
double exchanged(const Table& t) {
    double e = 0;
    for (const auto& row : t.rows)
        for (const char* c : {"W_tau", "W_loads", "E_dissipated"}) e = test::worst_of(e, std::abs(row[t.column(c)]));
    return e;
}

// The worst difference between the column `name` and the running integral of
// power(row) over the samples by the composite trapezoidal rule (an oracle
// independent of the integrator: O(h²) at the sample spacing h).
template <class Power>
double worst_against_quadrature(const Table& t, const std::string& name, Power power) {
    const size_t c = t.column(name);
    double integral = 0, worst = std::abs(t.rows.front()[c]);
    for (size_t k = 1; k < t.rows.size(); ++k) {
        integral += 0.5 * (power(t.rows[k - 1]) + power(t.rows[k])) * (t.rows[k][0] - t.rows[k - 1][0]);
        worst = test::worst_of(worst, std::abs(t.rows[k][c] - integral));
    }
    return worst;
}

// The damped pendulum swings down and loses most of its energy to the damping:
// E(t) − E(0) is large, the drift net of the dissipated energy round-off small,
// and E_dissipated is ∫ b θ̇² dt (b typed in from the model file).
TEST(Simulate, CheckDampedPendulumDriftNetOfDissipationIsTiny) {
    const std::string dir = test::make_temp_dir("simulate_pendulum");
    const auto r = simulate(pendulum_model(), "--free --from 0.3 --duration 10 --rate 1000 --out " + dir + "/p.csv" + kTight);
    ASSERT_EQ(r.status, 0) << r.output;
    const double change = summary_number(r, kChange), drift = summary_number(r, kDrift);
    EXPECT_GT(change, 10.0) << r.output;
    EXPECT_LT(drift, 1e-8 * change) << r.output;
    const Table t = read_csv(dir + "/p.csv");
    for (const auto& row : t.rows) {
        ASSERT_EQ(row[t.column("W_tau")], 0.0);  // free: no torque, no loads
        ASSERT_EQ(row[t.column("W_loads")], 0.0);
    }
    const double dissipated = t.rows.back()[t.column("E_dissipated")];
    EXPECT_GT(dissipated, 10.0);
    EXPECT_LT(csv_drift(t), 1e-8 * dissipated);
    const size_t qd = t.column("theta_dot");
    const double b = 0.25;
    EXPECT_LT(worst_against_quadrature(t, "E_dissipated", [&](const std::vector<double>& row) { return b * row[qd] * row[qd]; }),
              1e-5 * dissipated);
}

// A free undamped run: nothing flows in or out, and the drift is E(t) − E(0), the
// very number the summary gave before the balance was there (bit for bit: the
// energy flows stay exactly zero and leave the integrator's steps alone).
TEST(Simulate, CheckUndampedFreeDriftIsTheEnergyChange) {
    const auto r = simulate(lecture_model(), "--free --from 'pi/3, 0' --qd0 '0, 1'");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(summary_number(r, kChange), summary_number(r, kDrift)) << r.output;
    EXPECT_NE(r.output.find("W_tau = 0.000000 J"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("E_dissipated = 0.000000 J"), std::string::npos) << r.output;
    EXPECT_GT(summary_number(r, kDrift), 0.0);  // dopri5 at 1e-8 does drift a little
}

// The shipped gripper has viscous friction on the wrist, smooth and sign Coulomb
// friction on the fingers; the plant's friction and rotor are off the model's, so
// PD and computed torque feed back and the torques do work against friction. The
// balance closes to round-off of the energy exchanged, whatever evaluates the
// dynamics; W_tau is ∫ τ·q̇ dt and E_dissipated ∫ q̇ᵀD dt with the friction laws
// typed in from the model file at the plant's values.
TEST(Simulate, CheckDrivenGripperBalancesWorkAgainstFriction) {
    const std::string dir = test::make_temp_dir("simulate_gripper");
    const double bf = 2 * 1.5, fc = 0.5 * 0.6;  // the plant's (--mismatch)
    // (At the default PD gains and these tolerances the sign friction of the right
    // finger chatters about qd = 0 at the goal and the step size collapses.)
    for (const std::string run : {"--controller pd --gains 400,40", "--controller computed-torque",
                                  "--controller pd --gains 400,40 --evaluator tape"}) {
        SCOPED_TRACE(run);
        const auto r = simulate(test::model_path("gripper.yaml"),
                                "--to '2, 0.02, -0.02' --duration 2 --rate 1000 --mismatch bf=1.5,fc=0.6,Jm=1.3 " + run +
                                    " --out " + dir + "/g.csv" + kTight);
        ASSERT_EQ(r.status, 0) << r.output;
        const Table t = read_csv(dir + "/g.csv");
        const double e = exchanged(t);
        EXPECT_GT(e, 0.005);
        EXPECT_GT(t.rows.back()[t.column("E_dissipated")], 0.005);
        EXPECT_LT(csv_drift(t), 1e-8 * e);
        EXPECT_LT(summary_number(r, kDrift), 1e-8 * e) << r.output;
        const std::vector<std::string> joints = {"wrist", "left", "right"};
        const double w = worst_against_quadrature(t, "W_tau", [&](const std::vector<double>& row) {
            double p = 0;
            for (const auto& j : joints) p += row[t.column("tau_" + j)] * row[t.column(j + "_dot")];
            return p;
        });
        EXPECT_LT(w, 1e-4 * e);
        const size_t wd = t.column("wrist_dot"), ld = t.column("left_dot"), rd = t.column("right_dot");
        const double d = worst_against_quadrature(t, "E_dissipated", [&](const std::vector<double>& row) {
            const double sign = row[rd] > 0 ? 1.0 : row[rd] < 0 ? -1.0 : 0.0;
            return 0.01 * row[wd] * row[wd] + (bf * row[ld] + fc * std::tanh(row[ld] / 0.01)) * row[ld] +
                   (bf * row[rd] + fc * sign) * row[rd];
        });
        EXPECT_LT(d, 1e-4 * e);
    }
}

// The loads of tests/loads/two_link_tip_force.yaml do work: W_loads is ∫ Qᵀq̇ dt
// with Q typed in by hand (the model file's comment), in a free and in a driven run,
// compiled and taped.
TEST(Simulate, CheckLoadsWorkEntersTheBalance) {
    const std::string dir = test::make_temp_dir("simulate_loads");
    const double L1 = 1, L2 = 0.8, Fx = 2, Fy = -3, Nz = 0.5, Fn = 1.5;
    for (const std::string run : {"--free --duration 3", "--to '1, -1' --duration 3 --controller computed-torque",
                                  "--free --duration 3 --evaluator tape",
                                  "--to '1, -1' --duration 3 --controller computed-torque --evaluator tape"}) {
        SCOPED_TRACE(run);
        const auto r = simulate(loads_model(), run + " --rate 1000 --out " + dir + "/l.csv" + kTight);
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("- W_loads + E_dissipated|"), std::string::npos) << r.output;
        const Table t = read_csv(dir + "/l.csv");
        const double e = exchanged(t);
        EXPECT_GT(std::abs(t.rows.back()[t.column("W_loads")]), 1.0);
        EXPECT_LT(csv_drift(t), 1e-8 * e);
        EXPECT_LT(summary_number(r, kDrift), 1e-8 * e) << r.output;
        const size_t q1 = t.column("theta1"), q2 = t.column("theta2"), v1 = t.column("theta1_dot"),
                     v2 = t.column("theta2_dot");
        EXPECT_LT(worst_against_quadrature(t, "W_loads",
                                           [&](const std::vector<double>& row) {
                                               const double s1 = std::sin(row[q1]), c1 = std::cos(row[q1]);
                                               const double s12 = std::sin(row[q1] + row[q2]),
                                                            c12 = std::cos(row[q1] + row[q2]);
                                               const double Q1 = -Fx * (L1 * s1 + L2 * s12) + Fy * (L1 * c1 + L2 * c12) +
                                                                 Nz + Fn * (L1 * std::cos(row[q2]) + L2);
                                               const double Q2 = -Fx * L2 * s12 + Fy * L2 * c12 + Fn * L2;
                                               return Q1 * row[v1] + Q2 * row[v2];
                                           }),
                  1e-4 * e);
    }
}

// The balance is a check that can fail: a coarse integration (loose tolerances,
// long output intervals) leaves a drift many orders above the tight run's, on the
// free damped pendulum and on a driven damped arm.
TEST(Simulate, CheckCoarseIntegrationShowsInTheDrift) {
    for (const auto& [model, args] : std::vector<std::pair<std::string, std::string>>{
             {pendulum_model(), "--free --from 0.3"},
             {damped_model(), "--to 'pi/2, -pi/3' --duration 3 --controller pd --gains 400,40 --mismatch b1=3"}}) {
        SCOPED_TRACE(args);
        const auto tight = simulate(model, args + kTight);
        const auto coarse = simulate(model, args + " --rtol 1e-2 --atol 1e-2 --rate 1");
        ASSERT_EQ(tight.status, 0) << tight.output;
        ASSERT_EQ(coarse.status, 0) << coarse.output;
        const double scale = summary_number(tight, kChange);
        EXPECT_LT(summary_number(tight, kDrift), 1e-8 * scale) << tight.output;
        EXPECT_GT(summary_number(coarse, kDrift), 1e-4 * scale) << coarse.output;
    }
}

// NumericDynamics that misreports the dissipation (a broken balance): D scaled, or
// left out altogether.
class WrongDissipation : public NumericDynamics {
public:
    WrongDissipation(const NumericDynamics& d, double factor) : d_(d), factor_(factor) {}
    int dof() const override { return d_.dof(); }
    int parameter_count() const override { return d_.parameter_count(); }
    void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p,
                          double* tau) const override {
        d_.inverse_dynamics(q, qd, qdd, p, tau);
    }
    void forward_dynamics(const double* q, const double* qd, const double* tau, const double* p,
                          double* qdd) const override {
        d_.forward_dynamics(q, qd, tau, p, qdd);
    }
    double kinetic_energy(const double* q, const double* qd, const double* p) const override {
        return d_.kinetic_energy(q, qd, p);
    }
    double potential_energy(const double* q, const double* p) const override { return d_.potential_energy(q, p); }
    void dissipative_forces(const double* qd, const double* p, double* D) const override {
        d_.dissipative_forces(qd, p, D);
        for (int i = 0; i < dof(); ++i) D[i] *= factor_;
    }
    void load_forces(const double* q, const double* p, double* Q) const override { d_.load_forces(q, p, Q); }
    bool has_dissipation() const override { return factor_ != 0 && d_.has_dissipation(); }
    bool has_loads() const override { return d_.has_loads(); }
    std::string description() const override { return "wrong dissipation"; }

private:
    const NumericDynamics& d_;
    double factor_;
};

SimulationResult run_free(const NumericDynamics& dynamics, const Model& model, std::vector<double> q0) {
    SimulationSetup s;
    s.dynamics = &dynamics;
    for (const auto& p : model.parameters) s.model_parameters.push_back(*p.value);
    s.plant_parameters = s.model_parameters;
    s.qd0.assign(q0.size(), 0.0);
    s.q0 = std::move(q0);
    s.duration = 10;
    s.integrator.rtol = 1e-10;
    s.integrator.atol = 1e-12;
    return simulate(s);
}

TEST(Simulate, CheckWrongDissipationBreaksTheBalance) {
    const Model model = load_model(pendulum_model());
    const TapeDynamics tape(model, derive_lagrange(model));
    ASSERT_TRUE(tape.has_dissipation());
    ASSERT_FALSE(tape.has_loads());
    const SimulationResult right = run_free(tape, model, {0.3});
    EXPECT_GT(right.max_energy_change, 10.0);
    EXPECT_LT(right.max_energy_drift, 1e-9 * right.energy_scale);
    for (double factor : {0.99, 1.01, 0.0}) {
        SCOPED_TRACE(factor);
        const WrongDissipation wrong(tape, factor);
        const SimulationResult r = run_free(wrong, model, {0.3});
        // The motion is the same; only the bookkeeping is off, by 1 % of ~14 J (or all of it).
        EXPECT_EQ(r.stats.accepted, right.stats.accepted);
        EXPECT_GT(r.max_energy_drift, 1e-3 * r.energy_scale);
    }
}

// The energy flows ride along in the state without changing the steps: the motion
// of a system integrated with extra components (whose error the test ignores) is
// the motion without them, bit for bit, and the extra components are integrated
// to the integrator's order (here ∫ cos t dt = sin t).
TEST(Simulate, CheckRidingComponentsLeaveTheStepsAlone) {
    const OdeSystem pendulum = [](const State& x, State& dxdt, double t) {
        dxdt[0] = x[1];
        dxdt[1] = -9.81 * std::sin(x[0]) - 0.1 * x[1];
        if (x.size() > 2) dxdt[2] = std::cos(t);
    };
    for (StepperKind kind : {StepperKind::Dopri5, StepperKind::CashKarp54}) {
        IntegratorOptions o;
        o.stepper = kind;
        o.rtol = 1e-9;
        o.atol = 1e-11;
        AdaptiveIntegrator plain(o);
        o.controlled = 2;
        AdaptiveIntegrator riding(o);
        State a = {1.0, 0.0}, b = {1.0, 0.0, 0.0};
        std::vector<State> steps_a, steps_b;
        for (int k = 0; k < 20; ++k) {
            plain.advance(pendulum, a, 0.5 * k, 0.5 * (k + 1), [&](double, const State& x) { steps_a.push_back(x); });
            riding.advance(pendulum, b, 0.5 * k, 0.5 * (k + 1), [&](double, const State& x) { steps_b.push_back(x); });
        }
        ASSERT_EQ(steps_a.size(), steps_b.size());
        EXPECT_EQ(plain.stats().rejected, riding.stats().rejected);
        for (size_t k = 0; k < steps_a.size(); ++k) {
            ASSERT_EQ(steps_a[k][0], steps_b[k][0]) << k;
            ASSERT_EQ(steps_a[k][1], steps_b[k][1]) << k;
        }
        EXPECT_NEAR(b[2], std::sin(10.0), 1e-9);
    }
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
              "theta2_ref,T,V,W_tau,W_loads,E_dissipated");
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
    for (const std::string& path : {lecture_model(), damped_model(), test::model_path("gripper.yaml"), loads_model()}) {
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
                                                     power_terms_code(inputs.model, inputs.lagrange), cache_dir());
        const TapeDynamics tape(inputs.model, inputs.lagrange);
        ASSERT_EQ(tape.dof(), compiled->dof());
        // D and Q where the model has them (two_link_damped and gripper; the loads model).
        const bool damped = path != lecture_model() && path != loads_model(), loaded = path == loads_model();
        EXPECT_EQ(tape.has_dissipation(), damped);
        EXPECT_EQ(compiled->has_dissipation(), damped);
        EXPECT_EQ(tape.has_loads(), loaded);
        EXPECT_EQ(compiled->has_loads(), loaded);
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
            // D and Q, tape against compiled, then against the energy: along the
            // motion under tau, dE/dt = qd·(tau + Q − D).
            Eigen::VectorXd d_t(n), d_c(n), l_t(n), l_c(n);
            tape.dissipative_forces(qd.data(), p.data(), d_t.data());
            compiled->dissipative_forces(qd.data(), p.data(), d_c.data());
            tape.load_forces(q.data(), p.data(), l_t.data());
            compiled->load_forces(q.data(), p.data(), l_c.data());
            ASSERT_LT(test::rel_err(d_t, d_c), 1e-11) << "D";
            ASSERT_LT(test::rel_err(l_t, l_c), 1e-11) << "Q";
            ASSERT_EQ(d_c.norm() > 0, damped);
            ASSERT_EQ(l_c.norm() > 0, loaded);
            // dE/dt by a central difference along q + h qd + h²/2 qdd, qd + h qdd.
            Eigen::VectorXd acc(n);
            compiled->forward_dynamics(q.data(), qd.data(), tau_c.data(), p.data(), acc.data());
            auto energy = [&](double h) {
                const Eigen::VectorXd qh = q + h * qd + 0.5 * h * h * acc, qdh = qd + h * acc;
                return compiled->kinetic_energy(qh.data(), qdh.data(), p.data()) +
                       compiled->potential_energy(qh.data(), p.data());
            };
            const double h = 1e-5, dEdt = (energy(h) - energy(-h)) / (2 * h);
            const double power = qd.dot(tau_c + l_c - d_c);
            ASSERT_LT(std::abs(dEdt - power), 1e-5 * (1 + std::abs(power) + qd.norm() * tau_c.norm())) << "dE/dt";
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
