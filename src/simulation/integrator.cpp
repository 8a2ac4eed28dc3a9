#include "simulation/integrator.hpp"

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>

namespace eomgen {

namespace odeint = boost::numeric::odeint;

StepperKind parse_stepper(const std::string& name) {
    if (name == "dopri5") return StepperKind::Dopri5;
    if (name == "cash-karp54") return StepperKind::CashKarp54;
    throw std::invalid_argument("unknown stepper '" + name + "' (dopri5 or cash-karp54)");
}

AdaptiveIntegrator::AdaptiveIntegrator(IntegratorOptions options) : options_(options) {
    if (!(options_.rtol > 0) || !(options_.atol > 0) || !std::isfinite(options_.rtol) || !std::isfinite(options_.atol))
        throw std::invalid_argument("--rtol and --atol must be positive");
}

template <class Controlled>
void AdaptiveIntegrator::advance_with(Controlled stepper, const OdeSystem& f, State& x, double t0, double t1,
                                      const std::function<void(double, const State&)>& on_step) {
    auto counted = [&](const State& s, State& d, double t) {
        ++stats_.evaluations;
        f(s, d, t);
    };
    double t = t0;
    const double span = t1 - t0;
    if (dt_ <= 0) dt_ = std::min(span, 1e-3);
    while (t < t1) {
        const bool last = t + dt_ >= t1 - 1e-12 * std::abs(t1);
        const double suggested = dt_;
        double dt = last ? t1 - t : dt_;
        if (stats_.accepted + stats_.rejected >= options_.max_steps)
            throw std::runtime_error("integration stopped at t = " + std::to_string(t) + " s after " +
                                     std::to_string(options_.max_steps) +
                                     " steps: the system is stiff here (high gains on small inertias?) or the "
                                     "tolerances too tight");
        const odeint::controlled_step_result r = stepper.try_step(counted, x, t, dt);
        if (r == odeint::success) {
            ++stats_.accepted;
            if (last) t = t1;  // exactly, whatever rounding the step's t + dt gave
            // A step shortened to reach t1 says nothing about the step size to come.
            dt_ = last ? std::max(dt, suggested) : dt;
            on_step(t, x);
        } else {
            ++stats_.rejected;
            dt_ = dt;
            if (dt_ < 1e-14 * std::max(1.0, std::abs(t)))
                throw std::runtime_error("step size underflow at t = " + std::to_string(t) + " s");
        }
    }
}

void AdaptiveIntegrator::advance(const OdeSystem& f, State& x, double t0, double t1,
                                 const std::function<void(double, const State&)>& on_step) {
    if (!(t1 > t0)) return;
    // A fresh controlled stepper per interval: no first-same-as-last derivative
    // survives a change of the right-hand side at t0.
    if (options_.stepper == StepperKind::Dopri5)
        advance_with(odeint::make_controlled(options_.atol, options_.rtol, odeint::runge_kutta_dopri5<State>()), f, x,
                     t0, t1, on_step);
    else
        advance_with(odeint::make_controlled(options_.atol, options_.rtol, odeint::runge_kutta_cash_karp54<State>()), f,
                     x, t0, t1, on_step);
}

}  // namespace eomgen
