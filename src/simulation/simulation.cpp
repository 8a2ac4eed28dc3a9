#include "simulation/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

namespace eomgen {

std::vector<double> gaussian_samples(unsigned long seed, size_t count, double sigma) {
    std::mt19937_64 engine(seed);
    // A uniform double in (0, 1] from the top 53 bits.
    auto uniform = [&] { return (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53; };
    std::vector<double> out;
    out.reserve(count + 1);
    while (out.size() < count) {
        const double r = std::sqrt(-2 * std::log(uniform())), phi = 2 * M_PI * uniform();
        out.push_back(sigma * r * std::cos(phi));
        out.push_back(sigma * r * std::sin(phi));
    }
    out.resize(count);
    return out;
}

namespace {

void check_setup(const SimulationSetup& s) {
    if (!s.dynamics) throw std::invalid_argument("no dynamics");
    const NumericDynamics& dyn = *s.dynamics;
    const auto un = static_cast<size_t>(dyn.dof());
    if (s.q0.size() != un || s.qd0.size() != un) throw std::invalid_argument("initial state of the wrong size");
    if (s.model_parameters.size() != static_cast<size_t>(dyn.parameter_count()) ||
        s.plant_parameters.size() != s.model_parameters.size())
        throw std::invalid_argument("parameter values of the wrong size");
    if (!(s.duration > 0) || !std::isfinite(s.duration)) throw std::invalid_argument("the duration must be positive");
    if (!(s.rate > 0) || !std::isfinite(s.rate)) throw std::invalid_argument("the output rate must be positive");
    if (s.plan && s.plan->dof() != dyn.dof()) throw std::invalid_argument("the plan has the wrong number of joints");
}

// One run of simulate (simulation.hpp): the closed loop (plan, controller, plant),
// its state with the energy flows, and what is recorded along it.
class ClosedLoopRun {
public:
    explicit ClosedLoopRun(const SimulationSetup& s)
        : s_(s),
          dyn_(*s.dynamics),
          n_(dyn_.dof()),
          un_(static_cast<size_t>(n_)),
          controller_(s.plan ? s.law : ControlLaw::Free, s.gains, dyn_, s.model_parameters, s.actuated),
          intervals_(std::max(1L, static_cast<long>(std::ceil(s.duration * s.rate - 1e-9)))),
          q_ref_(un_), qd_ref_(un_), qdd_ref_(un_), tau_(un_), qdd_(un_), dissipative_(un_, 0.0), loads_(un_, 0.0) {
        // Output times t_k, the last one the end of the run.
        for (long k = 0; k < intervals_; ++k) times_.push_back(static_cast<double>(k) / s.rate);
        times_.push_back(s.duration);
        const auto count = static_cast<size_t>(intervals_) * un_;
        noise_ = s.noise_sigma > 0 ? gaussian_samples(s.seed, count, s.noise_sigma) : std::vector<double>(count, 0.0);
        breaks_ = s.plan ? s.plan->breakpoints() : std::vector<double>{};
        r_.max_error.assign(un_, 0.0);
        r_.peak_torque.assign(un_, 0.0);
        r_.peak_power.assign(un_, 0.0);
    }

    SimulationResult run() {
        State x(2 * un_ + 3, 0.0);
        std::copy(s_.q0.begin(), s_.q0.end(), x.begin());
        std::copy(s_.qd0.begin(), s_.qd0.end(), x.begin() + n_);
        evaluate(x, 0.0);
        {
            const auto [T, V] = record(x, true);
            sample(x, 0.0, T, V);
        }
        IntegratorOptions options = s_.integrator;
        options.controlled = 2 * un_;  // the energy flows follow the motion's steps
        AdaptiveIntegrator integrator(options);
        const OdeSystem system = [this](const State& xs, State& dxdt, double t) { derivative(xs, dxdt, t); };
        const auto on_step = [this](double t, const State& xs) {
            evaluate(xs, t);
            record(xs, false);
        };
        for (long k = 0; k < intervals_; ++k) {
            interval_ = k;
            const double t0 = times_[static_cast<size_t>(k)], t1 = times_[static_cast<size_t>(k) + 1];
            // Restart at the plan's breakpoints inside the interval too.
            double a = t0;
            for (double b : breaks_)
                if (b > t0 && b < t1) {
                    integrator.advance(system, x, a, b, on_step);
                    a = b;
                }
            integrator.advance(system, x, a, t1, on_step);
            for (double v : x)
                if (!std::isfinite(v)) throw std::runtime_error("the state diverged at t = " + std::to_string(t1) + " s");
            evaluate(x, t1);  // the values at the sample (still interval k's noise)
            const auto [T, V] = energy(x);
            sample(x, t1, T, V);
            if (s_.progress) s_.progress(static_cast<double>(k + 1) / static_cast<double>(intervals_));
        }
        r_.stats = integrator.stats();
        return std::move(r_);
    }

private:
    bool passive(size_t i) const { return !s_.actuated.empty() && !s_.actuated[i]; }

    // The closed loop at time t in output interval interval_: reference, torque, acceleration.
    void evaluate(const State& x, double t) {
        const double* q = x.data();
        const double* qd = x.data() + n_;
        if (s_.plan)
            s_.plan->evaluate(t, q_ref_.data(), qd_ref_.data(), qdd_ref_.data());
        else
            std::copy(s_.q0.begin(), s_.q0.end(), q_ref_.begin());
        controller_.torque(q_ref_.data(), qd_ref_.data(), qdd_ref_.data(), q, qd, tau_.data());
        for (size_t i = 0; i < un_; ++i) {
            if (passive(i)) {  // no plan, no actuator: the reference is the joint itself
                q_ref_[i] = q[i];
                tau_[i] = 0;
                continue;
            }
            tau_[i] += noise_[static_cast<size_t>(interval_) * un_ + i];
        }
        dyn_.forward_dynamics(q, qd, tau_.data(), s_.plant_parameters.data(), qdd_.data());
        for (size_t i = 0; i < un_; ++i)
            if (!std::isfinite(qdd_[i]))
                throw std::runtime_error("forward dynamics failed at t = " + std::to_string(t) +
                                         " s: the mass matrix is singular there (a massless link or point masses on "
                                         "the axis leave a coordinate without inertia), so M qdd = tau - H - G - D "
                                         "has no unique solution");
    }

    // dx/dt of the state: q, qd, then the energy flows W_τ, W_Q, E_D (simulation.hpp).
    void derivative(const State& x, State& dxdt, double t) {
        evaluate(x, t);
        const double* qd = x.data() + n_;
        if (dyn_.has_dissipation()) dyn_.dissipative_forces(qd, s_.plant_parameters.data(), dissipative_.data());
        if (dyn_.has_loads()) dyn_.load_forces(x.data(), s_.plant_parameters.data(), loads_.data());
        double p_tau = 0, p_loads = 0, p_dissipated = 0;
        for (size_t i = 0; i < un_; ++i) {
            dxdt[i] = x[un_ + i];
            dxdt[un_ + i] = qdd_[i];
            p_tau += tau_[i] * qd[i];
            p_loads += loads_[i] * qd[i];
            p_dissipated += dissipative_[i] * qd[i];
        }
        dxdt[work_torque()] = p_tau;
        dxdt[work_loads()] = p_loads;
        dxdt[dissipated()] = p_dissipated;
    }

    size_t work_torque() const { return 2 * un_; }
    size_t work_loads() const { return 2 * un_ + 1; }
    size_t dissipated() const { return 2 * un_ + 2; }

    std::pair<double, double> energy(const State& x) const {
        const double T = dyn_.kinetic_energy(x.data(), x.data() + n_, s_.plant_parameters.data());
        const double V = dyn_.potential_energy(x.data(), s_.plant_parameters.data());
        return {T, V};
    }

    // Figures at a state just evaluated.
    std::pair<double, double> record(const State& x, bool first) {
        const auto [T, V] = energy(x);
        const double E = T + V;
        if (first) r_.initial_energy = last_energy_ = E;
        const double w_tau = x[work_torque()], w_loads = x[work_loads()], lost = x[dissipated()];
        r_.max_energy_change = std::max(r_.max_energy_change, std::abs(E - r_.initial_energy));
        r_.max_energy_drift = std::max(r_.max_energy_drift, std::abs(E - r_.initial_energy - (w_tau + w_loads) + lost));
        r_.energy_scale = std::max({r_.energy_scale, std::abs(r_.initial_energy), T, std::abs(w_tau), std::abs(w_loads),
                                    std::abs(lost)});
        r_.max_energy_step = std::max(r_.max_energy_step, E - last_energy_);
        r_.max_kinetic_energy = std::max(r_.max_kinetic_energy, T);
        last_energy_ = E;
        for (size_t i = 0; i < un_; ++i) {
            if (s_.plan) r_.max_error[i] = std::max(r_.max_error[i], std::abs(x[i] - q_ref_[i]));
            r_.peak_torque[i] = std::max(r_.peak_torque[i], std::abs(tau_[i]));
            r_.peak_power[i] = std::max(r_.peak_power[i], std::abs(tau_[i] * x[un_ + i]));
        }
        return {T, V};
    }

    void sample(const State& x, double t, double T, double V) {
        Sample smp;
        smp.t = t;
        smp.q.assign(x.begin(), x.begin() + n_);
        smp.qd.assign(x.begin() + n_, x.begin() + 2 * n_);
        smp.qdd = qdd_;
        smp.tau = tau_;
        smp.q_ref = q_ref_;
        smp.T = T;
        smp.V = V;
        smp.work_torque = x[work_torque()];
        smp.work_loads = x[work_loads()];
        smp.dissipated = x[dissipated()];
        r_.samples.push_back(std::move(smp));
    }

    const SimulationSetup& s_;
    const NumericDynamics& dyn_;
    const int n_;
    const size_t un_;
    const Controller controller_;
    const long intervals_;
    std::vector<double> times_, noise_, breaks_;
    std::vector<double> q_ref_, qd_ref_, qdd_ref_, tau_, qdd_, dissipative_, loads_;
    long interval_ = 0;
    double last_energy_ = 0;
    SimulationResult r_;
};

}  // namespace

SimulationResult simulate(const SimulationSetup& s) {
    const auto wall0 = std::chrono::steady_clock::now();
    check_setup(s);
    SimulationResult r = ClosedLoopRun(s).run();
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

}  // namespace eomgen
