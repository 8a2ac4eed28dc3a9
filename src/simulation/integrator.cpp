#include "simulation/integrator.hpp"

#include <boost/numeric/odeint.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eomgen {

namespace odeint = boost::numeric::odeint;

namespace {

// odeint's default_error_checker (with a_x = a_dxdt = 1, as make_controlled builds
// it), err = max_i |err_i| / (atol + rtol (|x_i| + dt |dxdt_i|)), over the first
// `count` components only (all when count is 0), the same operations in the same
// order: on those components it gives the same number bit for bit.
class LeadingErrorChecker {
public:
    using value_type = double;
    using algebra_type = odeint::range_algebra;
    using operations_type = odeint::default_operations;

    LeadingErrorChecker(double atol, double rtol, size_t count) : atol_(atol), rtol_(rtol), count_(count) {}

    template <class S, class D, class E, class T>
    double error(algebra_type&, const S& x_old, const D& dxdt_old, E& x_err, T dt) const {
        return error(x_old, dxdt_old, x_err, dt);
    }
    template <class S, class D, class E, class T>
    double error(const S& x_old, const D& dxdt_old, E& x_err, T dt) const {
        using std::abs;
        const size_t n = count_ == 0 ? x_err.size() : std::min(count_, x_err.size());
        const double a_dxdt = 1.0 * abs(static_cast<double>(dt));
        double worst = 0;
        for (size_t i = 0; i < n; ++i) {
            x_err[i] = abs(x_err[i]) / (atol_ + rtol_ * (1.0 * abs(x_old[i]) + a_dxdt * abs(dxdt_old[i])));
            worst = std::max(worst, abs(x_err[i]));
        }
        return worst;
    }

private:
    double atol_, rtol_;
    size_t count_;
};

template <class Stepper>
odeint::controlled_runge_kutta<Stepper, LeadingErrorChecker> controlled(const IntegratorOptions& o) {
    return odeint::controlled_runge_kutta<Stepper, LeadingErrorChecker>(
        LeadingErrorChecker(o.atol, o.rtol, o.controlled));
}

}  // namespace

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
        advance_with(controlled<odeint::runge_kutta_dopri5<State>>(options_), f, x, t0, t1, on_step);
    else
        advance_with(controlled<odeint::runge_kutta_cash_karp54<State>>(options_), f, x, t0, t1, on_step);
}

}  // namespace eomgen
