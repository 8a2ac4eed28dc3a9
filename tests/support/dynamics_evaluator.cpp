#include "support/dynamics_evaluator.hpp"

namespace eomgen::test {

DynamicsEvaluator::DynamicsEvaluator(const Model& model, const Dynamics& d) : n_(model.dof()) {
    const GiNaC::exmap defaults = model.default_values();
    std::vector<GiNaC::ex> outs;
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j) outs.push_back(d.M[i][j]);
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j) outs.push_back(d.C[i][j]);
    for (const auto* v : {&d.H, &d.G, &d.D, &d.tau})
        for (int i = 0; i < n_; ++i) outs.push_back((*v)[i]);
    outs.push_back(d.T);
    outs.push_back(d.V);
    std::vector<GiNaC::symbol> inputs;
    for (const auto& s : model.q()) inputs.push_back(s);
    for (const auto& s : model.qd()) inputs.push_back(s);
    for (const auto& s : model.qdd()) inputs.push_back(s);
    eval_ = std::make_unique<Evaluator>(outs, inputs, defaults);
}

DynamicsEvaluator::Values DynamicsEvaluator::operator()(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                        const Eigen::VectorXd& qdd) const {
    std::vector<double> in(3 * n_);
    for (int i = 0; i < n_; ++i) {
        in[i] = q[i];
        in[n_ + i] = qd[i];
        in[2 * n_ + i] = qdd[i];
    }
    const std::vector<double> out = (*eval_)(in);
    Values v;
    v.M.resize(n_, n_);
    v.C.resize(n_, n_);
    size_t k = 0;
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j) v.M(i, j) = out[k++];
    for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j) v.C(i, j) = out[k++];
    for (auto* vec : {&v.H, &v.G, &v.D, &v.tau}) {
        vec->resize(n_);
        for (int i = 0; i < n_; ++i) (*vec)[i] = out[k++];
    }
    v.T = out[k++];
    v.V = out[k++];
    return v;
}

Eigen::VectorXd random_vector(std::mt19937& rng, int n, double range) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = range * (2.0 * (static_cast<double>(rng()) / 4294967295.0) - 1.0);
    return v;
}

}  // namespace eomgen::test
