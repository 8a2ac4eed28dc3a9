#include "simulation/controller.hpp"

#include <Eigen/Dense>

#include <algorithm>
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

Controller::Controller(ControlLaw law, Gains gains, const NumericDynamics& model, std::vector<double> parameters,
                       std::vector<bool> actuated)
    : law_(law), gains_(gains), model_(model), parameters_(std::move(parameters)), actuated_(std::move(actuated)),
      work_(static_cast<size_t>(model.dof())), h_(work_.size()), column_(work_.size()) {
    if (actuated_.empty()) actuated_.assign(work_.size(), true);
    if (actuated_.size() != work_.size()) throw std::invalid_argument("the actuated joints: one flag per joint");
    underactuated_ = std::find(actuated_.begin(), actuated_.end(), false) != actuated_.end();
}

void Controller::partial_feedback_linearization(const double* q_ref, const double* qd_ref, const double* qdd_ref,
                                                const double* q, const double* qd, double* tau) const {
    const int n = model_.dof();
    // M(q) column by column and h = H + G + D from the inverse dynamics:
    // h = ID(q, qd, 0), M e_j = ID(q, qd, e_j) - h.
    std::fill(work_.begin(), work_.end(), 0.0);
    model_.inverse_dynamics(q, qd, work_.data(), parameters_.data(), h_.data());
    Eigen::MatrixXd M(n, n);
    for (int j = 0; j < n; ++j) {
        work_[static_cast<size_t>(j)] = 1;
        model_.inverse_dynamics(q, qd, work_.data(), parameters_.data(), column_.data());
        work_[static_cast<size_t>(j)] = 0;
        for (int i = 0; i < n; ++i) M(i, j) = column_[static_cast<size_t>(i)] - h_[static_cast<size_t>(i)];
    }
    std::vector<int> a, p;
    for (int i = 0; i < n; ++i) (actuated_[static_cast<size_t>(i)] ? a : p).push_back(i);
    const int na = static_cast<int>(a.size()), np = static_cast<int>(p.size());
    Eigen::VectorXd v(na), e(na), ed(na), ha(na), hp(np);
    for (int k = 0; k < na; ++k) {
        const int i = a[static_cast<size_t>(k)];
        e(k) = q_ref[i] - q[i];
        ed(k) = qd_ref[i] - qd[i];
        v(k) = qdd_ref[i] + (law_ == ControlLaw::ComputedTorque ? gains_.kd * ed(k) + gains_.kp * e(k) : 0.0);
        ha(k) = h_[static_cast<size_t>(i)];
    }
    for (int k = 0; k < np; ++k) hp(k) = h_[static_cast<size_t>(p[static_cast<size_t>(k)])];
    auto block = [&](const std::vector<int>& rows, const std::vector<int>& cols) {
        Eigen::MatrixXd b(rows.size(), cols.size());
        for (size_t r = 0; r < rows.size(); ++r)
            for (size_t c = 0; c < cols.size(); ++c) b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = M(rows[r], cols[c]);
        return b;
    };
    const Eigen::MatrixXd Maa = block(a, a), Map = block(a, p), Mpa = block(p, a), Mpp = block(p, p);
    const Eigen::VectorXd qdd_p = -Mpp.ldlt().solve(hp + Mpa * v);
    Eigen::VectorXd tau_a = Maa * v + Map * qdd_p + ha;
    if (law_ == ControlLaw::PD) tau_a += gains_.kp * e + gains_.kd * ed;
    for (int i = 0; i < n; ++i) tau[i] = 0;
    for (int k = 0; k < na; ++k) tau[a[static_cast<size_t>(k)]] = tau_a(k);
}

void Controller::torque(const double* q_ref, const double* qd_ref, const double* qdd_ref, const double* q,
                        const double* qd, double* tau) const {
    const int n = model_.dof();
    if (underactuated_ && law_ != ControlLaw::Free) {
        partial_feedback_linearization(q_ref, qd_ref, qdd_ref, q, qd, tau);
        return;
    }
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
