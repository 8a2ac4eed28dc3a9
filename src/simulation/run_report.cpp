#include "simulation/run_report.hpp"

#include <iomanip>
#include <sstream>
#include <vector>

#include "simulation/controller.hpp"
#include "simulation/summary_table.hpp"
#include "simulation/trajectory.hpp"

namespace eomgen {

namespace {

std::string fixed(double v, int precision = 3) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

std::string general(double v) {
    std::ostringstream s;
    s << std::setprecision(4) << v;
    return s.str();
}

std::string sci(double v) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << v;
    return s.str();
}

std::vector<bool> prismatic_coordinates(const Model& model) {
    std::vector<bool> prismatic;
    for (int i = 0; i < model.dof(); ++i) prismatic.push_back(model.coordinate(i).type == JointType::Prismatic);
    return prismatic;
}

// What the controller does on an underactuated model (simulation/controller.hpp).
std::string underactuated_method(ControlLaw law) {
    const std::string pfl =
        "collocated partial feedback linearization: the actuated torques that give the actuated joints the "
        "commanded acceleration v, with the passive accelerations from the full dynamics (their rows of "
        "M qdd + H + G + D = 0), at the measured state";
    switch (law) {
        case ControlLaw::None: return pfl + ", v = qdd_ref (no feedback)";
        case ControlLaw::PD: return pfl + ", v = qdd_ref, plus PD on the actuated joints";
        case ControlLaw::ComputedTorque: return pfl + ", v = qdd_ref + Kd e' + Kp e on the actuated joints";
        case ControlLaw::Free: break;
    }
    return "free motion";
}

// The per-joint table (no tracking error in free runs) and the largest tracking error.
void print_joint_table(std::ostream& out, const Model& model, const RunPlan& plan, const SimulationResult& result,
                       bool free) {
    const std::vector<std::string> names = model.coordinate_names();
    const std::vector<bool> prismatic = prismatic_coordinates(model);
    std::vector<std::string> headers = {"joint"};
    if (!free) headers.push_back("max error");
    headers.insert(headers.end(), {"peak torque", "peak power"});
    std::vector<std::vector<SummaryCell>> rows;
    size_t worst = 0;
    for (size_t i = 0; i < names.size(); ++i) {
        if (result.max_error[i] > result.max_error[worst]) worst = i;
        std::vector<SummaryCell> row;
        if (!free)
            row.push_back(plan.setup.actuated[i] ? SummaryCell{sci(result.max_error[i]), prismatic[i] ? "m" : "rad"}
                                                 : SummaryCell{"passive", ""});
        row.push_back({general(result.peak_torque[i]), prismatic[i] ? "N" : "N·m"});
        row.push_back({general(result.peak_power[i]), "W"});
        rows.push_back(std::move(row));
    }
    out << summary_table(headers, names, rows);
    if (!free)
        out << "max tracking error: " << sci(result.max_error[worst]) << " " << (prismatic[worst] ? "m" : "rad") << " ("
            << names[worst] << ")\n";
}

// The energy E = T + V, where it went, and the drift net of it (simulation.hpp).
void print_energy(std::ostream& out, const SimulationResult& result, bool loads) {
    const Sample& end = result.samples.back();
    out << "energy: E(0) = " << fixed(result.initial_energy, 6) << " J, E(end) = " << fixed(end.T + end.V, 6)
        << " J, max |E - E(0)| = " << sci(result.max_energy_change) << " J\n";
    out << "energy in and out: work of the torques W_tau = " << fixed(end.work_torque, 6) << " J";
    if (loads) out << ", of the loads W_loads = " << fixed(end.work_loads, 6) << " J";
    out << ", dissipated by damping and friction E_dissipated = " << fixed(end.dissipated, 6) << " J\n";
    out << "energy drift: max |E - E(0) - W_tau" << (loads ? " - W_loads" : "")
        << " + E_dissipated| = " << sci(result.max_energy_drift) << " J";
    if (result.energy_scale > 0) out << " (relative " << sci(result.max_energy_drift / result.energy_scale) << ")";
    out << "\n";
}

}  // namespace

std::string run_description(const RunPlan& plan, const RunRequest& request) {
    return request.free ? std::string("free motion")
                        : std::string(profile_name(plan.profile)) + " profile, " + control_law_name(plan.law);
}

std::string run_summary(const Model& model, const RunPlan& plan, const RunRequest& r, const SimulationResult& result,
                        const std::string& dynamics, bool loads) {
    std::ostringstream out;
    out << "simulated " << model.name << ": " << run_description(plan, r) << " over " << r.duration << " s, "
        << result.samples.size() << " samples at " << r.rate << " Hz\n";
    out << "dynamics: " << dynamics << "\n";
    if (plan.underactuated() && !r.free)
        out << "underactuated: " << plan.passive_names << " passive (actuated: false): no torque there, no plan for "
            << (plan.passive_names.find(',') == std::string::npos ? "it" : "them") << "; "
            << underactuated_method(plan.law) << "\n";
    out << "integration: " << r.stepper << ", rtol " << sci(r.rtol) << ", atol " << sci(r.atol) << ": "
        << result.stats.accepted << " steps (" << result.stats.rejected << " rejected), " << result.stats.evaluations
        << " evaluations, " << fixed(result.wall_seconds, 3) << " s\n";
    print_joint_table(out, model, plan, result, r.free);
    print_energy(out, result, loads);
    return out.str();
}

PlotSpec run_plot_spec(const Model& model, const RunRequest& r, const std::string& what, const std::string& csv) {
    PlotSpec spec;
    spec.title = "eomgen simulate: " + (model.title.empty() ? model.name : model.title) + " — " + what +
                 (r.noise > 0 ? ", torque noise " + sci(r.noise) : "") +
                 (r.mismatch.empty() ? "" : ", mismatch " + r.mismatch);
    spec.coordinates = model.coordinate_names();
    spec.prismatic = prismatic_coordinates(model);
    spec.reference = !r.free;
    spec.torques = !r.free || r.noise > 0;  // a free run applies no torque but the noise
    spec.csv = csv;
    return spec;
}

}  // namespace eomgen
