// What `eomgen simulate` is asked to run, from its options as the user typed them
// (values as expressions, lists as text: value_parser.hpp), made into a
// SimulationSetup: the checks of every option, the start, the plan through the via
// points at their times, the controller and its gains, the integrator. Everything but
// the dynamics (SimulationSetup::dynamics), which the caller makes from the model.
//
// Every error is a std::invalid_argument whose message names the option.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"
#include "simulation/simulation.hpp"

namespace eomgen {

/// The options of a run (docs/commands.md, "simulate"), with the program's defaults.
struct RunRequest {
    std::string from, to, via, via_times, qd0;  // joint values; via points "q1, q2; q1, q2"
    double duration = 10;
    std::string profile = "cubic";
    double cruise = 1.5;
    std::string controller = "none";
    std::string gains;  // "kp,kd" or "kp"
    double noise = 0;
    unsigned long seed = 1;
    std::string mismatch, set;  // NAME=FACTOR,... and NAME=VALUE,...
    bool free = false;
    double rtol = 1e-8, atol = 1e-10;
    std::string stepper = "dopri5";
    double rate = 100;
};

struct RunPlan {
    SimulationSetup setup;  // everything but `dynamics` and `progress`
    Profile profile = Profile::Cubic;
    ControlLaw law = ControlLaw::None;
    /// The passive coordinates (actuated: false), comma-separated; "" when none.
    std::string passive_names;
    bool underactuated() const { return !passive_names.empty(); }
};

/// Checks `request` against `model` (which has moving joints) and plans the run.
RunPlan plan_run(const Model& model, const RunRequest& request);

}  // namespace eomgen
