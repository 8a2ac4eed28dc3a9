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
    Controller(ControlLaw law, Gains gains, const NumericDynamics& model, std::vector<double> parameters);

    /// τ for the reference (q_ref, q̇_ref, q̈_ref) and the state (q, q̇).
    void torque(const double* q_ref, const double* qd_ref, const double* qdd_ref, const double* q, const double* qd,
                double* tau) const;
    ControlLaw law() const { return law_; }

private:
    ControlLaw law_;
    Gains gains_;
    const NumericDynamics& model_;
    std::vector<double> parameters_;
    mutable std::vector<double> work_;
};

}  // namespace eomgen
