#include "simulation/run_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "simulation/value_parser.hpp"

namespace eomgen {

namespace {

void check_run_numbers(const RunRequest& r) {
    if (!(r.duration > 0) || !std::isfinite(r.duration)) throw std::invalid_argument("--duration must be positive");
    if (!(r.rate > 0) || !std::isfinite(r.rate) || r.duration * r.rate > 1e7)
        throw std::invalid_argument("--rate must be positive (and duration x rate at most 1e7 samples)");
    if (!(r.noise >= 0) || !std::isfinite(r.noise)) throw std::invalid_argument("--noise must be >= 0");
}

// The times of the plan's points: 0, the via points' (given, or evenly spaced), the duration.
std::vector<double> point_times(const RunRequest& r, const ValueParser& parse, size_t vias) {
    std::vector<double> times = {0.0};
    if (!r.via_times.empty()) {
        const std::vector<double> vt = parse.list("--via-times", r.via_times);
        if (vt.size() != vias)
            throw std::invalid_argument("--via-times: expected " + std::to_string(vias) + " times (one per via point), got " +
                                        std::to_string(vt.size()));
        for (double t : vt) {
            if (!(t > times.back()) || !(t < r.duration))
                throw std::invalid_argument("--via-times must increase strictly within (0, duration)");
            times.push_back(t);
        }
    } else {
        for (size_t k = 1; k <= vias; ++k)
            times.push_back(r.duration * static_cast<double>(k) / static_cast<double>(vias + 1));
    }
    times.push_back(r.duration);
    return times;
}

// The plan from `from` through --via to --to. The plan lists the actuated joints
// only; a passive joint's entries stay at its --from value (the controller never
// reads them).
JointTrajectory planned_motion(const Model& model, const RunRequest& r, const ValueParser& parse, Profile profile,
                               const std::vector<double>& from, const std::vector<bool>& actuated, bool underactuated) {
    if (r.to.empty())
        throw std::invalid_argument(std::string("--to is required (the goal, one value per ") +
                                    (underactuated ? "actuated " : "") + "joint), or --free");
    const int n = model.dof();
    auto full_point = [&](const std::vector<double>& actuated_values) {
        std::vector<double> p = from;
        size_t k = 0;
        for (int i = 0; i < n; ++i)
            if (actuated[static_cast<size_t>(i)]) p[static_cast<size_t>(i)] = actuated_values[k++];
        return p;
    };
    std::vector<std::vector<double>> points = {from};
    if (!r.via.empty())
        for (auto& p : parse.points("--via", r.via, model, true)) points.push_back(full_point(p));
    points.push_back(full_point(parse.joints("--to", r.to, model, true)));
    const std::vector<double> times = point_times(r, parse, points.size() - 2);
    if (profile == Profile::Trapezoid && !(r.cruise > 1 && r.cruise <= 2))
        throw std::invalid_argument("--cruise must lie in (1, 2]");
    return JointTrajectory(profile, points, times, r.cruise);
}

Gains gains_of(const RunRequest& r, const ValueParser& parse, ControlLaw law, Gains gains) {
    if (r.gains.empty()) return gains;
    if (law != ControlLaw::PD && law != ControlLaw::ComputedTorque)
        throw std::invalid_argument("--gains needs --controller pd or computed-torque");
    const std::vector<double> g = parse.list("--gains", r.gains);
    if (g.size() != 1 && g.size() != 2) throw std::invalid_argument("--gains: expected kp,kd (or kp alone)");
    gains.kp = g[0];
    gains.kd = g.size() == 2 ? g[1] : 2 * std::sqrt(std::max(0.0, g[0]));
    if (!(gains.kp >= 0) || !(gains.kd >= 0)) throw std::invalid_argument("--gains must be >= 0");
    return gains;
}

}  // namespace

RunPlan plan_run(const Model& model, const RunRequest& r) {
    const int n = model.dof();
    RunPlan plan;
    SimulationSetup& setup = plan.setup;
    // Parameter values: defaults, --set, then the plant's --mismatch factors.
    const std::vector<double> values = run_parameter_values(model, r.set);
    const std::vector<double> plant = plant_parameter_values(model, values, r.mismatch);
    const ValueParser parse(model, values);
    setup.duration = r.duration;
    check_run_numbers(r);
    const std::vector<double> from =
        r.from.empty() ? std::vector<double>(static_cast<size_t>(n), 0.0) : parse.joints("--from", r.from, model);
    plan.profile = parse_profile(r.profile);
    for (int i = 0; i < n; ++i) {
        setup.actuated.push_back(model.coordinate(i).actuated);
        if (!setup.actuated.back()) plan.passive_names += (plan.passive_names.empty() ? "" : ", ") + model.coordinate(i).name;
    }
    if (plan.underactuated() && std::find(setup.actuated.begin(), setup.actuated.end(), true) == setup.actuated.end() &&
        !r.free)
        throw std::invalid_argument("every joint of " + model.name + " is passive (actuated: false): there is nothing to "
                                    "plan; simulate its free motion with --free");
    plan.law = parse_control_law(r.controller);
    if (r.free) {
        if (!r.to.empty() || !r.via.empty()) throw std::invalid_argument("--free simulates no plan: drop --to and --via");
        if (plan.law != ControlLaw::None) throw std::invalid_argument("--free applies no control: drop --controller");
        plan.law = ControlLaw::Free;
    } else {
        setup.plan.emplace(planned_motion(model, r, parse, plan.profile, from, setup.actuated, plan.underactuated()));
    }
    if (r.via_times.size() && r.via.empty()) throw std::invalid_argument("--via-times needs --via");
    setup.gains = gains_of(r, parse, plan.law, setup.gains);
    setup.q0 = from;
    setup.qd0 = r.qd0.empty() ? std::vector<double>(static_cast<size_t>(n), 0.0) : parse.joints("--qd0", r.qd0, model);
    setup.law = plan.law;
    setup.rate = r.rate;
    setup.noise_sigma = r.noise;
    setup.seed = r.seed;
    setup.integrator.stepper = parse_stepper(r.stepper);
    setup.integrator.rtol = r.rtol;
    setup.integrator.atol = r.atol;
    if (!(r.rtol > 0) || !(r.atol > 0)) throw std::invalid_argument("--rtol and --atol must be positive");
    setup.model_parameters = values;
    setup.plant_parameters = plant;
    return plan;
}

}  // namespace eomgen
