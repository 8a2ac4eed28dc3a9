#include "simulation/run_table.hpp"

#include <cstdio>

namespace eomgen {

std::vector<std::string> run_table_columns(const std::vector<std::string>& c) {
    std::vector<std::string> cols = {"t"};
    for (const auto& q : c) cols.push_back(q);
    for (const auto& q : c) cols.push_back(q + "_dot");
    for (const auto& q : c) cols.push_back(q + "_ddot");
    for (const auto& q : c) cols.push_back("tau_" + q);
    for (const auto& q : c) cols.push_back(q + "_ref");
    for (const char* c : {"T", "V", "W_tau", "W_loads", "E_dissipated"}) cols.push_back(c);
    return cols;
}

std::string run_table_csv(const std::vector<std::string>& coordinates, const SimulationResult& result) {
    std::string out;
    const auto cols = run_table_columns(coordinates);
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
    out += "\n";
    char buf[32];
    auto put = [&](double v, bool first = false) {
        std::snprintf(buf, sizeof buf, "%.15g", v);
        if (!first) out += ',';
        out += buf;
    };
    for (const Sample& s : result.samples) {
        put(s.t, true);
        for (const auto* v : {&s.q, &s.qd, &s.qdd, &s.tau, &s.q_ref})
            for (double x : *v) put(x);
        for (double x : {s.T, s.V, s.work_torque, s.work_loads, s.dissipated}) put(x);
        out += "\n";
    }
    return out;
}

}  // namespace eomgen
