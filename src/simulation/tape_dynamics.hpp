// NumericDynamics from the Evaluator tape (simplification/evaluator.hpp): the
// fallback when no C++ compiler is available. The derived τ, M, H + G + D, T and V
// are compiled into flat tapes over (q, qd, qdd, parameters), and so are D and Q
// for the power balance; forward dynamics factorises M (Cholesky, as the generated
// code does) and solves M qdd = tau - (H + G + D - Q).
#pragma once

#include <memory>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "simplification/evaluator.hpp"
#include "simulation/numeric_dynamics.hpp"

namespace eomgen {

class TapeDynamics : public NumericDynamics {
public:
    /// `d` derived from `model`; parameters in model order are inputs.
    TapeDynamics(const Model& model, const Dynamics& d);
    int dof() const override { return n_; }
    int parameter_count() const override { return np_; }
    void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p,
                          double* tau) const override;
    void forward_dynamics(const double* q, const double* qd, const double* tau, const double* p,
                          double* qdd) const override;
    double kinetic_energy(const double* q, const double* qd, const double* p) const override;
    double potential_energy(const double* q, const double* p) const override;
    void dissipative_forces(const double* qd, const double* p, double* D) const override;
    void load_forces(const double* q, const double* p, double* Q) const override;
    bool has_dissipation() const override { return has_dissipation_; }
    bool has_loads() const override { return has_loads_; }
    std::string description() const override;

private:
    int n_ = 0, np_ = 0;
    bool has_dissipation_ = false, has_loads_ = false;
    // inputs: q qd qdd p / q qd p / q qd p / q p / qd p / q p
    std::unique_ptr<Evaluator> tau_, m_and_h_, T_, V_, D_, Q_;
};

}  // namespace eomgen
