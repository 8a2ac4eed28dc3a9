// One simulation run: a planned trajectory (or none, for free motion), the
// torques a controller computes from it with the model's parameters, and the
// plant — the same dynamics under possibly different (mismatched) parameters —
// integrated forward:  M(q) q̈ = τ + w − H(q, q̇) − G(q) − D(q̇),
// with w Gaussian torque noise (seeded; one value per joint held over each output
// interval, i.e. sampled at the output rate).
//
// The result holds the state at the output times t_k = k / rate (and at the end)
// and the run's figures, taken at every accepted integration step as well:
// maximum tracking error |q − q_ref|, peak |τ| and peak power |τ q̇| per joint,
// the change of the total energy E = T + V and its drift net of the energy that
// flowed in and out. Along the motion dE/dt = q̇ᵀτ + q̇ᵀQ − q̇ᵀD (Q the loads'
// generalized forces, D damping and friction; H does no work and G = ∂V/∂q), so
//   W_τ(t) = ∫ q̇ᵀτ dt,  W_Q(t) = ∫ q̇ᵀQ dt,  E_D(t) = ∫ q̇ᵀD dt
// are integrated with the state (the same steps and Runge–Kutta method, outside
// the error test so that the steps stay those of the motion alone), and
//   drift(t) = E(t) − E(0) − W_in(t) + E_D(t),   W_in = W_τ + W_Q,
// is zero for the exact solution: what remains is integration error. Without
// torques, loads, damping and friction it is E(t) − E(0).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "simulation/controller.hpp"
#include "simulation/integrator.hpp"
#include "simulation/numeric_dynamics.hpp"
#include "simulation/trajectory.hpp"

namespace eomgen {

struct SimulationSetup {
    const NumericDynamics* dynamics = nullptr;
    std::vector<double> model_parameters;  // what the controller believes
    std::vector<double> plant_parameters;  // what is simulated
    std::optional<JointTrajectory> plan;   // absent: free motion from q0, qd0
    std::vector<double> q0, qd0;           // the plant's initial state
    ControlLaw law = ControlLaw::None;
    Gains gains;
    /// Per joint whether it has an actuator (empty: every joint). A passive joint
    /// gets no torque and no torque noise, and its q_ref is its own q (no plan):
    /// controller.hpp, underactuated models.
    std::vector<bool> actuated;
    double duration = 10;
    double rate = 100;         // output samples per second
    double noise_sigma = 0;    // standard deviation of the torque noise, N·m (N)
    unsigned long seed = 1;
    IntegratorOptions integrator;
    /// Called with the fraction done after each output interval.
    std::function<void(double)> progress;
};

struct Sample {
    double t = 0;
    std::vector<double> q, qd, qdd, tau, q_ref;
    double T = 0, V = 0;
    double work_torque = 0;  // W_τ(t): the work of the applied torques (noise included)
    double work_loads = 0;   // W_Q(t): the work of the model's loads
    double dissipated = 0;   // E_D(t): the energy damping and friction took
};

struct SimulationResult {
    std::vector<Sample> samples;
    std::vector<double> max_error;    // per joint, max |q − q_ref| (planned runs)
    std::vector<double> peak_torque;  // per joint, max |τ| (applied, noise included)
    std::vector<double> peak_power;   // per joint, max |τ q̇|
    double initial_energy = 0;
    double max_energy_change = 0;     // max |E(t) − E(0)|
    double max_energy_drift = 0;      // max |E(t) − E(0) − W_in(t) + E_D(t)|
    /// The largest energy in play, the scale of the drift: max of |E(0)|, T, |W_τ|,
    /// |W_Q| and E_D over the run.
    double energy_scale = 0;
    double max_kinetic_energy = 0;
    double max_energy_step = 0;       // max E(t_{k+1}) − E(t_k) over consecutive steps (> 0: a rise)
    IntegrationStats stats;
    double wall_seconds = 0;
};

/// Runs the simulation; throws std::invalid_argument for inconsistent setups and
/// std::runtime_error when the integration fails.
SimulationResult simulate(const SimulationSetup& setup);

/// Gaussian samples from a seeded Mersenne Twister by the Box–Muller transform,
/// mapped portably (the standard distributions differ between libraries), so a
/// seed gives the same noise everywhere.
std::vector<double> gaussian_samples(unsigned long seed, size_t count, double sigma);

}  // namespace eomgen
