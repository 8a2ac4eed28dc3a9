// The numeric dynamics the simulator runs on, whatever evaluates them: compiled
// code generated for the model (compiled_dynamics.hpp) or, without a compiler, the
// Evaluator tape (tape_dynamics.hpp).
//
// Every call takes the parameter values explicitly (model parameter order), so one
// instance serves both the model the controller believes in and the mismatched
// plant that is simulated. Arrays hold dof() doubles (q, qd, qdd, tau).
#pragma once

#include <string>

namespace eomgen {

class NumericDynamics {
public:
    virtual ~NumericDynamics() = default;
    virtual int dof() const = 0;
    virtual int parameter_count() const = 0;
    /// tau = M(q) qdd + H(q, qd) + G(q) + D(qd).
    virtual void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p,
                                  double* tau) const = 0;
    /// qdd solving M(q) qdd = tau - H - G - D.
    virtual void forward_dynamics(const double* q, const double* qd, const double* tau, const double* p,
                                  double* qdd) const = 0;
    virtual double kinetic_energy(const double* q, const double* qd, const double* p) const = 0;
    virtual double potential_energy(const double* q, const double* p) const = 0;
    /// The generalized forces besides the actuators' torques that make E = T + V
    /// change, dE/dt = q̇ᵀ(τ + Q − D): D(q̇), the dissipative terms of the joints'
    /// damping and friction (their power q̇ᵀD is dissipated), and Q(q), the
    /// generalized forces of the model's loads (`loads:`; power q̇ᵀQ put in).
    virtual void dissipative_forces(const double* qd, const double* p, double* D) const = 0;
    virtual void load_forces(const double* q, const double* p, double* Q) const = 0;
    /// Whether D, respectively Q, is not identically zero (the model has damping or
    /// friction, respectively loads).
    virtual bool has_dissipation() const = 0;
    virtual bool has_loads() const = 0;
    /// How the functions are evaluated, for messages ("compiled ...", "tape ...").
    virtual std::string description() const = 0;
};

}  // namespace eomgen
