// Simulating a model: what `eomgen simulate` does (docs/commands.md, "simulate";
// docs/library-api.md). A joint trajectory is planned through via points, the
// torques that realise it are computed by inverse dynamics (open loop, or with PD or
// computed-torque feedback), and the forward dynamics M qdd = tau - H - G - D are
// integrated under them; or the model moves freely from a start state.
#pragma once

#include <functional>
#include <string>

#include "eomgen/result.hpp"

namespace eomgen::api {

/// The options of a run, with the program's defaults. Joint values and lists are
/// text, as on the command line: expressions in numbers, pi, sin cos tan sqrt exp and
/// the model's parameters, joints separated by commas, via points by semicolons.
struct SimulateOptions {
    std::string from;       ///< start position, one value per joint (default all 0)
    std::string to;         ///< goal position (required unless `free`)
    std::string via;        ///< via points "q1, q2; q1, q2; ..."
    std::string via_times;  ///< their times in s (default evenly spaced)
    double duration = 10;   ///< s
    std::string profile = "cubic";  ///< cubic, quintic or trapezoid
    double cruise = 1.5;            ///< trapezoid: cruise speed over mean speed, in (1, 2]
    std::string controller = "none";  ///< none, pd or computed-torque
    std::string gains;                ///< "kp,kd" or "kp" (default 100,20)
    double noise = 0;                 ///< standard deviation of Gaussian torque noise
    unsigned long seed = 1;           ///< of the noise
    std::string mismatch;             ///< "NAME=FACTOR,...": the plant's parameters differ
    std::string set;                  ///< "NAME=VALUE,...": parameter values of the run
    bool free = false;                ///< free motion from `from` with velocity `qd0`, tau = 0
    std::string qd0;                  ///< initial velocities (default all 0)
    bool damping_free = false;        ///< ignore the joints' damping
    double rtol = 1e-8, atol = 1e-10; ///< the integrator's tolerances
    std::string stepper = "dopri5";   ///< dopri5 or cash-karp54
    double rate = 100;                ///< output samples per second

    /// How the dynamics are evaluated: generated C++ compiled into `cache_dir`
    /// (default $XDG_CACHE_HOME/eomgen or ~/.cache/eomgen), falling back to the
    /// Evaluator tape when no compiler works; or the tape always.
    enum class Evaluator { Compiled, Tape };
    Evaluator evaluator = Evaluator::Compiled;
    std::string cache_dir;
    /// Draw the run as a PNG (gnuplot), into SimulationReport::png.
    bool plot = false;
    /// Called with the fraction of the run done, in [0, 1], as it goes.
    std::function<void(double)> progress;
    /// Called with what the program says on stderr while it runs: the dynamics
    /// compiled (and where they are kept), or why the tape is used instead.
    std::function<void(const std::string&)> note;
};

struct SimulationReport {
    /// What the program prints: the run, the dynamics, the integration, the joints'
    /// tracking errors, peak torques and powers, the energy balance.
    std::string text;
    /// The run as CSV (`--out`): t, q, qd, qdd, tau, q_ref per joint, T, V, W_tau,
    /// W_loads, E_dissipated.
    std::string csv;
    /// The PNG figure when SimulateOptions::plot (`--plot`); empty otherwise.
    std::string png;
    int samples = 0;
    /// The largest |q - q_ref| over the actuated joints (0 for a free run).
    double max_tracking_error = 0;
    /// The largest |E - E(0) - W_tau - W_loads + E_dissipated| over the run, J.
    double max_energy_drift = 0;
};

/// Runs the simulation of `model` (which must have moving joints). Throws Error: an
/// option that does not fit the model names the option; a failed integration says
/// where it stopped.
SimulationReport simulate(const LoadedModel& model, const SimulateOptions& options);

}  // namespace eomgen::api
