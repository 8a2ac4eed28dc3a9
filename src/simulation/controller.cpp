#include "simulation/controller.hpp"

#include <stdexcept>

namespace eomgen {

ControlLaw parse_control_law(const std::string& name) {
    if (name == "none") return ControlLaw::None;
    if (name == "pd") return ControlLaw::PD;
    if (name == "computed-torque") return ControlLaw::ComputedTorque;
    throw std::invalid_argument("unknown controller '" + name + "' (none, pd or computed-torque)");
}

const char* control_law_name(ControlLaw law) {
    switch (law) {
        case ControlLaw::None: return "open loop";
        case ControlLaw::PD: return "PD + feedforward";
        case ControlLaw::ComputedTorque: return "computed torque";
        case ControlLaw::Free: return "free motion";
    }
    return "?";
}

Controller::Controller(ControlLaw law, Gains gains, const NumericDynamics& model, std::vector<double> parameters)
    : law_(law), gains_(gains), model_(model), parameters_(std::move(parameters)),
      work_(static_cast<size_t>(model.dof())) {}

void Controller::torque(const double* q_ref, const double* qd_ref, const double* qdd_ref, const double* q,
                        const double* qd, double* tau) const {
    const int n = model_.dof();
    switch (law_) {
        case ControlLaw::Free:
            for (int i = 0; i < n; ++i) tau[i] = 0;
            return;
        case ControlLaw::None:
            model_.inverse_dynamics(q_ref, qd_ref, qdd_ref, parameters_.data(), tau);
            return;
        case ControlLaw::PD:
            model_.inverse_dynamics(q_ref, qd_ref, qdd_ref, parameters_.data(), tau);
            for (int i = 0; i < n; ++i) tau[i] += gains_.kp * (q_ref[i] - q[i]) + gains_.kd * (qd_ref[i] - qd[i]);
            return;
        case ControlLaw::ComputedTorque:
            for (int i = 0; i < n; ++i)
                work_[static_cast<size_t>(i)] =
                    qdd_ref[i] + gains_.kd * (qd_ref[i] - qd[i]) + gains_.kp * (q_ref[i] - q[i]);
            model_.inverse_dynamics(q, qd, work_.data(), parameters_.data(), tau);
            return;
    }
}

}  // namespace eomgen
