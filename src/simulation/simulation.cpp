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

SimulationResult simulate(const SimulationSetup& s) {
    const auto wall0 = std::chrono::steady_clock::now();
    if (!s.dynamics) throw std::invalid_argument("no dynamics");
    const NumericDynamics& dyn = *s.dynamics;
    const int n = dyn.dof();
    const auto un = static_cast<size_t>(n);
    if (s.q0.size() != un || s.qd0.size() != un) throw std::invalid_argument("initial state of the wrong size");
    if (s.model_parameters.size() != static_cast<size_t>(dyn.parameter_count()) ||
        s.plant_parameters.size() != s.model_parameters.size())
        throw std::invalid_argument("parameter values of the wrong size");
    if (!(s.duration > 0) || !std::isfinite(s.duration)) throw std::invalid_argument("the duration must be positive");
    if (!(s.rate > 0) || !std::isfinite(s.rate)) throw std::invalid_argument("the output rate must be positive");
    if (s.plan && s.plan->dof() != n) throw std::invalid_argument("the plan has the wrong number of joints");

    const ControlLaw law = s.plan ? s.law : ControlLaw::Free;
    const Controller controller(law, s.gains, dyn, s.model_parameters, s.actuated);
    auto passive = [&](size_t i) { return !s.actuated.empty() && !s.actuated[i]; };

    // Output times t_k, the last one the end of the run.
    std::vector<double> times;
    const long intervals = std::max(1L, static_cast<long>(std::ceil(s.duration * s.rate - 1e-9)));
    for (long k = 0; k < intervals; ++k) times.push_back(static_cast<double>(k) / s.rate);
    times.push_back(s.duration);
    const std::vector<double> noise =
        s.noise_sigma > 0 ? gaussian_samples(s.seed, static_cast<size_t>(intervals) * un, s.noise_sigma)
                          : std::vector<double>(static_cast<size_t>(intervals) * un, 0.0);
    const std::vector<double> breaks = s.plan ? s.plan->breakpoints() : std::vector<double>{};

    // The closed loop at time t in output interval k: reference, torque, acceleration.
    std::vector<double> q_ref(un), qd_ref(un), qdd_ref(un), tau(un), qdd(un);
    long interval = 0;
    auto evaluate = [&](const State& x, double t) {
        const double* q = x.data();
        const double* qd = x.data() + n;
        if (s.plan)
            s.plan->evaluate(t, q_ref.data(), qd_ref.data(), qdd_ref.data());
        else
            std::copy(s.q0.begin(), s.q0.end(), q_ref.begin());
        controller.torque(q_ref.data(), qd_ref.data(), qdd_ref.data(), q, qd, tau.data());
        for (size_t i = 0; i < un; ++i) {
            if (passive(i)) {  // no plan, no actuator: the reference is the joint itself
                q_ref[i] = q[i];
                tau[i] = 0;
                continue;
            }
            tau[i] += noise[static_cast<size_t>(interval) * un + i];
        }
        dyn.forward_dynamics(q, qd, tau.data(), s.plant_parameters.data(), qdd.data());
        for (size_t i = 0; i < un; ++i)
            if (!std::isfinite(qdd[i]))
                throw std::runtime_error("forward dynamics failed at t = " + std::to_string(t) +
                                         " s: the mass matrix is singular there (a massless link or point masses on "
                                         "the axis leave a coordinate without inertia), so M qdd = tau - H - G - D "
                                         "has no unique solution");
    };
    // The state: q, qd, then the energy flows W_τ, W_Q, E_D (simulation.hpp).
    const size_t kWorkTorque = 2 * un, kWorkLoads = 2 * un + 1, kDissipated = 2 * un + 2;
    std::vector<double> dissipative(un, 0.0), loads(un, 0.0);
    const OdeSystem system = [&](const State& x, State& dxdt, double t) {
        evaluate(x, t);
        const double* qd = x.data() + n;
        if (dyn.has_dissipation()) dyn.dissipative_forces(qd, s.plant_parameters.data(), dissipative.data());
        if (dyn.has_loads()) dyn.load_forces(x.data(), s.plant_parameters.data(), loads.data());
        double p_tau = 0, p_loads = 0, p_dissipated = 0;
        for (size_t i = 0; i < un; ++i) {
            dxdt[i] = x[un + i];
            dxdt[un + i] = qdd[i];
            p_tau += tau[i] * qd[i];
            p_loads += loads[i] * qd[i];
            p_dissipated += dissipative[i] * qd[i];
        }
        dxdt[kWorkTorque] = p_tau;
        dxdt[kWorkLoads] = p_loads;
        dxdt[kDissipated] = p_dissipated;
    };

    SimulationResult r;
    r.max_error.assign(un, 0.0);
    r.peak_torque.assign(un, 0.0);
    r.peak_power.assign(un, 0.0);
    double last_energy = 0;
    auto energy = [&](const State& x) {
        const double T = dyn.kinetic_energy(x.data(), x.data() + n, s.plant_parameters.data());
        const double V = dyn.potential_energy(x.data(), s.plant_parameters.data());
        return std::pair<double, double>(T, V);
    };
    // Figures at a state just evaluated.
    auto record = [&](const State& x, bool first) {
        const auto [T, V] = energy(x);
        const double E = T + V;
        if (first) r.initial_energy = last_energy = E;
        const double w_tau = x[kWorkTorque], w_loads = x[kWorkLoads], dissipated = x[kDissipated];
        r.max_energy_change = std::max(r.max_energy_change, std::abs(E - r.initial_energy));
        r.max_energy_drift =
            std::max(r.max_energy_drift, std::abs(E - r.initial_energy - (w_tau + w_loads) + dissipated));
        r.energy_scale = std::max({r.energy_scale, std::abs(r.initial_energy), T, std::abs(w_tau), std::abs(w_loads),
                                   std::abs(dissipated)});
        r.max_energy_step = std::max(r.max_energy_step, E - last_energy);
        r.max_kinetic_energy = std::max(r.max_kinetic_energy, T);
        last_energy = E;
        for (size_t i = 0; i < un; ++i) {
            if (s.plan) r.max_error[i] = std::max(r.max_error[i], std::abs(x[i] - q_ref[i]));
            r.peak_torque[i] = std::max(r.peak_torque[i], std::abs(tau[i]));
            r.peak_power[i] = std::max(r.peak_power[i], std::abs(tau[i] * x[un + i]));
        }
        return std::pair<double, double>(T, V);
    };
    auto sample = [&](const State& x, double t, double T, double V) {
        Sample smp;
        smp.t = t;
        smp.q.assign(x.begin(), x.begin() + n);
        smp.qd.assign(x.begin() + n, x.begin() + 2 * n);
        smp.qdd = qdd;
        smp.tau = tau;
        smp.q_ref = q_ref;
        smp.T = T;
        smp.V = V;
        smp.work_torque = x[kWorkTorque];
        smp.work_loads = x[kWorkLoads];
        smp.dissipated = x[kDissipated];
        r.samples.push_back(std::move(smp));
    };

    State x(2 * un + 3, 0.0);
    std::copy(s.q0.begin(), s.q0.end(), x.begin());
    std::copy(s.qd0.begin(), s.qd0.end(), x.begin() + n);
    evaluate(x, 0.0);
    {
        const auto [T, V] = record(x, true);
        sample(x, 0.0, T, V);
    }
    IntegratorOptions options = s.integrator;
    options.controlled = 2 * un;  // the energy flows follow the motion's steps
    AdaptiveIntegrator integrator(options);
    const auto on_step = [&](double t, const State& xs) {
        evaluate(xs, t);
        record(xs, false);
    };
    for (long k = 0; k < intervals; ++k) {
        interval = k;
        const double t0 = times[static_cast<size_t>(k)], t1 = times[static_cast<size_t>(k) + 1];
        // Restart at the plan's breakpoints inside the interval too.
        double a = t0;
        for (double b : breaks)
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
        if (s.progress) s.progress(static_cast<double>(k + 1) / static_cast<double>(intervals));
    }
    r.stats = integrator.stats();
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

}  // namespace eomgen
