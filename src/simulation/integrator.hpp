// Adaptive Runge–Kutta integration of the forward dynamics with Boost.Odeint
// (Ahnert & Mulansky, "Odeint – solving ordinary differential equations in C++",
// AIP Conf. Proc. 1389, 2011): Dormand–Prince 5(4) (default) or Cash–Karp 5(4),
// each step accepted when its error estimate err_i satisfies
//   |err_i| ≤ atol + rtol · (|x_i| + dt |ẋ_i|)      (odeint's default_error_checker).
// The state is x = [q; q̇], possibly followed by quantities integrated along with it
// (the simulation's work and dissipated energy): those are integrated by the same
// steps with the same method, but only the first `controlled` components enter the
// error test, so that they never change the steps taken. The caller advances one interval at a time: the
// stepper restarts at each interval's start (the right-hand side may change there:
// torque noise held per output interval, a profile's acceleration jumps), and
// the step size carries over from one interval to the next.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace eomgen {

enum class StepperKind { Dopri5, CashKarp54 };

/// "dopri5" | "cash-karp54"; throws std::invalid_argument otherwise.
StepperKind parse_stepper(const std::string& name);

struct IntegratorOptions {
    StepperKind stepper = StepperKind::Dopri5;
    double rtol = 1e-8;
    double atol = 1e-10;
    long max_steps = 5'000'000;  // over the whole run, accepted and rejected
    /// How many leading components of the state the error test judges (0: all).
    size_t controlled = 0;
};

struct IntegrationStats {
    long accepted = 0;
    long rejected = 0;
    long evaluations = 0;  // right-hand side calls
};

using State = std::vector<double>;
/// dx/dt = f(x, t), odeint's argument order.
using OdeSystem = std::function<void(const State& x, State& dxdt, double t)>;

class AdaptiveIntegrator {
public:
    explicit AdaptiveIntegrator(IntegratorOptions options);
    /// Integrates `x` from t0 to t1; `on_step(t, x)` after each accepted step (the
    /// last one at t1). Throws std::runtime_error when the step limit is reached or
    /// the step size underflows (a stiff or singular system).
    void advance(const OdeSystem& f, State& x, double t0, double t1,
                 const std::function<void(double, const State&)>& on_step);
    const IntegrationStats& stats() const { return stats_; }

private:
    template <class Controlled>
    void advance_with(Controlled stepper, const OdeSystem& f, State& x, double t0, double t1,
                      const std::function<void(double, const State&)>& on_step);
    IntegratorOptions options_;
    double dt_ = 0;  // the step size to try next (0: not yet known)
    IntegrationStats stats_;
};

}  // namespace eomgen
