// Joint torques from the planned motion and the measured state (Siciliano et al.,
// "Robotics: Modelling, Planning and Control", ch. 8). With e = q_ref − q:
//   none             open loop: τ = τ_ff = ID(q_ref, q̇_ref, q̈_ref), the inverse
//                    dynamics of the plan under the model's parameters (§8.1: the
//                    feedforward the plant follows exactly if the model is exact).
//   pd               τ = τ_ff + Kp e + Kd ė: decentralised PD about the feedforward
//                    (§8.3, independent joint control with feedforward compensation);
//                    Kp in N·m/rad (N/m), Kd in N·m·s/rad (N·s/m).
//   computed-torque  τ = ID(q, q̇, q̈_ref + Kd ė + Kp e) = M(q) v + H + G + D
//                    (§8.5.2, inverse dynamics control): the error obeys
//                    ë + Kd ė + Kp e = 0 when the model is exact; Kp in 1/s², Kd in 1/s.
//   free             τ = 0 (free motion).
// The same scalar gains apply to every joint.
//
// Underactuated models (joints with `actuated: false`): a passive joint gets no
// torque, and the plan is a plan for the actuated joints a only. The controller
// is collocated partial feedback linearization (Spong, "The swing up control
// problem for the Acrobot", 1995): with p the passive joints, the passive rows
//   M_pa q̈_a + M_pp q̈_p + h_p = 0      (h = H + G + D, no torque there)
// give the passive accelerations q̈_p = −M_pp⁻¹ (h_p + M_pa v) for a commanded
// actuated acceleration v, and the actuated torques that realise v are
//   τ_a = M_aa v + M_ap q̈_p + h_a = (M_aa − M_ap M_pp⁻¹ M_pa) v + h_a − M_ap M_pp⁻¹ h_p,
// at the measured state. Then q̈_a = v exactly when the model is exact, and the
// passive joints move freely under the coupling (their own zero dynamics):
//   none             v = q̈_ref (no feedback: errors are not corrected);
//   pd               that τ_a plus Kp e_a + Kd ė_a on the actuated joints;
//   computed-torque  v = q̈_ref + Kd ė_a + Kp e_a: the actuated error obeys
//                    ë + Kd ė + Kp e = 0 (exact model).
#pragma once

#include <string>
#include <vector>

#include "simulation/numeric_dynamics.hpp"

namespace eomgen {

enum class ControlLaw { None, PD, ComputedTorque, Free };

/// "none" | "pd" | "computed-torque"; throws std::invalid_argument otherwise.
ControlLaw parse_control_law(const std::string& name);
const char* control_law_name(ControlLaw law);

struct Gains {
    double kp = 100;
    double kd = 20;  // 2 sqrt(kp): critically damped error under computed torque
};

class Controller {
public:
    /// `model`: the dynamics the controller believes in, with `parameters`.
    /// `actuated`: per joint whether it has an actuator (empty: every joint).
    Controller(ControlLaw law, Gains gains, const NumericDynamics& model, std::vector<double> parameters,
               std::vector<bool> actuated = {});

    /// τ for the reference (q_ref, q̇_ref, q̈_ref) and the state (q, q̇).
    void torque(const double* q_ref, const double* qd_ref, const double* qdd_ref, const double* q, const double* qd,
                double* tau) const;
    ControlLaw law() const { return law_; }
    /// Whether some joint is passive.
    bool underactuated() const { return underactuated_; }

private:
    void partial_feedback_linearization(const double* q_ref, const double* qd_ref, const double* qdd_ref,
                                        const double* q, const double* qd, double* tau) const;

    ControlLaw law_;
    Gains gains_;
    const NumericDynamics& model_;
    std::vector<double> parameters_;
    std::vector<bool> actuated_;
    bool underactuated_ = false;
    mutable std::vector<double> work_, h_, column_;
};

}  // namespace eomgen
