#include "simulation/tape_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace eomgen {

namespace {

std::vector<GiNaC::symbol> concat(std::initializer_list<std::vector<GiNaC::symbol>> parts) {
    std::vector<GiNaC::symbol> out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

}  // namespace

TapeDynamics::TapeDynamics(const Model& model, const Dynamics& d) : n_(model.dof()) {
    std::vector<GiNaC::symbol> params;
    for (const auto& p : model.parameters) params.push_back(p.symbol);
    np_ = static_cast<int>(params.size());
    const auto q = model.q(), qd = model.qd(), qdd = model.qdd();
    tau_ = std::make_unique<Evaluator>(d.tau, concat({q, qd, qdd, params}));
    // D and Q (d.Q is empty without loads).
    const std::vector<GiNaC::ex> zeros(static_cast<size_t>(n_), GiNaC::ex(0));
    const std::vector<GiNaC::ex>& D = d.D.empty() ? zeros : d.D;
    const std::vector<GiNaC::ex>& Q = d.Q.empty() ? zeros : d.Q;
    std::vector<GiNaC::ex> mh;  // lower triangle of M row by row, then H + G + D - Q
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j <= i; ++j) mh.push_back(d.M[i][j]);
    for (int i = 0; i < n_; ++i) mh.push_back(d.H[i] + d.G[i] + D[i] - Q[i]);
    m_and_h_ = std::make_unique<Evaluator>(mh, concat({q, qd, params}));
    T_ = std::make_unique<Evaluator>(std::vector<GiNaC::ex>{d.T}, concat({q, qd, params}));
    V_ = std::make_unique<Evaluator>(std::vector<GiNaC::ex>{d.V}, concat({q, params}));
    D_ = std::make_unique<Evaluator>(D, concat({qd, params}));
    Q_ = std::make_unique<Evaluator>(Q, concat({q, params}));
    for (int i = 0; i < n_; ++i) {
        has_dissipation_ = has_dissipation_ || !D[static_cast<size_t>(i)].is_zero();
        has_loads_ = has_loads_ || !Q[static_cast<size_t>(i)].is_zero();
    }
}

void TapeDynamics::inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p,
                                    double* tau) const {
    std::vector<double> in;
    in.reserve(static_cast<size_t>(3 * n_ + np_));
    in.insert(in.end(), q, q + n_);
    in.insert(in.end(), qd, qd + n_);
    in.insert(in.end(), qdd, qdd + n_);
    in.insert(in.end(), p, p + np_);
    tau_->evaluate(in.data(), tau);
}

void TapeDynamics::forward_dynamics(const double* q, const double* qd, const double* tau, const double* p,
                                    double* qdd) const {
    std::vector<double> in;
    in.insert(in.end(), q, q + n_);
    in.insert(in.end(), qd, qd + n_);
    in.insert(in.end(), p, p + np_);
    std::vector<double> out(m_and_h_->output_count());
    m_and_h_->evaluate(in.data(), out.data());
    Eigen::MatrixXd M(n_, n_);
    size_t k = 0;
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j <= i; ++j) M(i, j) = M(j, i) = out[k++];
    Eigen::VectorXd rhs(n_);
    for (int i = 0; i < n_; ++i) rhs[i] = tau[i] - out[k++];
    Eigen::Map<Eigen::VectorXd>(qdd, n_) = M.llt().solve(rhs);
}

double TapeDynamics::kinetic_energy(const double* q, const double* qd, const double* p) const {
    std::vector<double> in(q, q + n_);
    in.insert(in.end(), qd, qd + n_);
    in.insert(in.end(), p, p + np_);
    double T = 0;
    T_->evaluate(in.data(), &T);
    return T;
}

double TapeDynamics::potential_energy(const double* q, const double* p) const {
    std::vector<double> in(q, q + n_);
    in.insert(in.end(), p, p + np_);
    double V = 0;
    V_->evaluate(in.data(), &V);
    return V;
}

void TapeDynamics::dissipative_forces(const double* qd, const double* p, double* D) const {
    std::vector<double> in(qd, qd + n_);
    in.insert(in.end(), p, p + np_);
    D_->evaluate(in.data(), D);
}

void TapeDynamics::load_forces(const double* q, const double* p, double* Q) const {
    std::vector<double> in(q, q + n_);
    in.insert(in.end(), p, p + np_);
    Q_->evaluate(in.data(), Q);
}

std::string TapeDynamics::description() const {
    return "Evaluator tape (" + std::to_string(tau_->tape_length() + m_and_h_->tape_length()) + " instructions)";
}

}  // namespace eomgen
