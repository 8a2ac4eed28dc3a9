// What `eomgen simulate` reports of a run: its one-line description ("cubic profile,
// open loop"), the summary it prints (the run, the dynamics, the integration, a
// table per joint of tracking error, peak torque and power, and where the energy
// went) and the figure's specification (simulation/plot.hpp).
#pragma once

#include <string>

#include "model/model.hpp"
#include "simulation/plot.hpp"
#include "simulation/run_plan.hpp"
#include "simulation/simulation.hpp"

namespace eomgen {

/// "free motion", or the profile and the control law: "cubic profile, open loop".
std::string run_description(const RunPlan& plan, const RunRequest& request);

/// The printed summary of `result`; `dynamics` describes the evaluator and `loads`
/// says whether the model has loads (their work is then reported apart).
std::string run_summary(const Model& model, const RunPlan& plan, const RunRequest& request,
                        const SimulationResult& result, const std::string& dynamics, bool loads);

/// The figure of the run `what` (run_description) whose table
/// (simulation/run_table.hpp) is `csv`.
PlotSpec run_plot_spec(const Model& model, const RunRequest& request, const std::string& what, const std::string& csv);

}  // namespace eomgen
