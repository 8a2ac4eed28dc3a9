// The simulated run as a CSV table (eomgen simulate --out): a header line, then one
// row per output sample. Columns, for coordinates q1..qn (the model's names):
//   t, q1..qn, q1_dot..qn_dot, q1_ddot..qn_ddot, tau_q1..tau_qn, q1_ref..qn_ref, T, V,
//   W_tau, W_loads, E_dissipated
// (time in s; positions, velocities, accelerations in the joints' units; torques
// in N·m or N; kinetic and potential energy, the work done by the torques and by
// the loads since t = 0 and the energy damping and friction dissipated since t = 0
// in J, so that T + V − E(0) − W_tau − W_loads + E_dissipated is the energy drift).
// Numbers with 15 significant digits.
#pragma once

#include <string>
#include <vector>

#include "simulation/simulation.hpp"

namespace eomgen {

std::vector<std::string> run_table_columns(const std::vector<std::string>& coordinates);
std::string run_table_csv(const std::vector<std::string>& coordinates, const SimulationResult& result);

}  // namespace eomgen
