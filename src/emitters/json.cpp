#include "emitters/json.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "emitters/linearize_json.hpp"
#include "model/cpp_names.hpp"
#include "simplification/cse.hpp"
#include "simplification/ginac_syntax.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// The "regressor" object (json.hpp); Y, Y_base (and Y_adaptive, Y_base_adaptive)
// through their own shared subexpressions.
nlohmann::ordered_json regressor_json(const Model& model, const Regressor& r, const BaseParameters& b,
                                      const AdaptiveRegressor* adaptive, GinacSyntax& str) {
    const int n = model.dof();
    const size_t cols = r.standard.size();
    std::vector<ex> all;
    for (const auto& row : r.Y) all.insert(all.end(), row.begin(), row.end());
    if (adaptive)
        for (const auto& row : adaptive->Y) all.insert(all.end(), row.begin(), row.end());
    const Program p = eliminate_common_subexpressions(all, temporary_prefix(model, "y"));
    nlohmann::ordered_json out, subs = nlohmann::ordered_json::array(), names = nlohmann::ordered_json::array();
    for (size_t i = 0; i < p.temps.size(); ++i) subs.push_back({p.temps[i].get_name(), str(p.definitions[i])});
    for (const auto& s : r.standard) names.push_back(s.name);
    // The columns `columns` of the matrix whose entries start at p.outputs[offset].
    auto matrix = [&](const std::vector<int>& columns, size_t offset) {
        nlohmann::ordered_json m = nlohmann::ordered_json::array();
        for (int i = 0; i < n; ++i) {
            nlohmann::ordered_json row = nlohmann::ordered_json::array();
            for (int c : columns) row.push_back(str(p.outputs[offset + i * cols + c]));
            m.push_back(row);
        }
        return m;
    };
    std::vector<int> every(cols);
    for (size_t c = 0; c < cols; ++c) every[c] = static_cast<int>(c);
    nlohmann::ordered_json base = nlohmann::ordered_json::array(), assumptions = nlohmann::ordered_json::array();
    for (const auto& e : b.parameters) base.push_back(str(e));
    for (const auto& e : b.assumptions) assumptions.push_back(str(e));
    out["subexpressions"] = subs;
    out["standard"] = names;
    out["Y"] = matrix(every, 0);
    out["base"] = base;
    out["Y_base"] = matrix(b.independent, 0);
    out["assumptions"] = assumptions;
    // With floating-point geometry: how closely the dependencies hold (one significant
    // digit, so that rounding cannot change the text).
    if (!b.exact) out["relation_error"] = std::stod(fmt::format("{:.0e}", b.relation_error));
    if (adaptive) {
        auto symbol_names = [](const std::vector<GiNaC::symbol>& v) {
            nlohmann::ordered_json a = nlohmann::ordered_json::array();
            for (const auto& s : v) a.push_back(s.get_name());
            return a;
        };
        out["reference_velocities"] = symbol_names(adaptive->qd_r);
        out["reference_accelerations"] = symbol_names(adaptive->qdd_r);
        out["Y_adaptive"] = matrix(every, n * cols);
        out["Y_base_adaptive"] = matrix(b.independent, n * cols);
    }
    return out;
}

// The model's part: name, title, method, coordinates (passive, coupled), the file's
// names, the parameters and gravity.
nlohmann::ordered_json model_json(const Model& model, Method method, GinacSyntax& str) {
    const int n = model.dof();
    nlohmann::ordered_json j;
    j["name"] = model.name;
    if (!model.title.empty()) j["title"] = model.title;
    j["method"] = method_name(method);
    j["coordinates"] = model.coordinate_names();
    // Passive joints (actuated: false), only where a model has them: tau is 0 there.
    std::vector<std::string> passive;
    for (int i = 0; i < n; ++i)
        if (!model.coordinate(i).actuated) passive.push_back(model.coordinate(i).name);
    if (!passive.empty()) j["passive"] = passive;
    // Coupled joints (mimic), only where a model has them: joint = multiplier * leader + offset.
    nlohmann::ordered_json coupled = nlohmann::ordered_json::array();
    for (const Link& l : model.links) {
        if (!l.joint.mimic) continue;
        const Coupling& c = *l.joint.mimic;
        auto number = [](const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); };
        coupled.push_back({{"joint", l.joint.name}, {"leader", c.leader}, {"multiplier", number(c.multiplier)},
                           {"offset", number(c.offset)}});
    }
    if (!coupled.empty()) j["coupled"] = coupled;
    // The file's own names where they differ (a URDF's), by the model's names.
    nlohmann::ordered_json links = nlohmann::ordered_json::object(), joints = nlohmann::ordered_json::object();
    for (const Link& l : model.links) {
        if (!l.source_name.empty()) links[l.name] = l.source_name;
        if (!l.joint.source_name.empty()) joints[l.joint.name] = l.joint.source_name;
    }
    if (!links.empty() || !joints.empty()) j["source_names"] = {{"links", links}, {"joints", joints}};
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& p : model.parameters) {
        if (p.value)
            params[p.name] = *p.value;
        else
            params[p.name] = nullptr;
    }
    j["parameters"] = params;
    j["gravity"] = {str(model.gravity[0]), str(model.gravity[1]), str(model.gravity[2])};

    return j;
}

// The results: T, V, M, H, G, D, Q, C, tau (shared subexpressions when the result is
// not small), the Newton–Euler reactions and lecture 2's coefficients of H, into `j`.
void dynamics_json(nlohmann::ordered_json& j, const Model& model, const Dynamics& d, const JsonOptions& options,
                   GinacSyntax& str) {
    const int n = model.dof();
    const std::vector<std::string> coords = model.coordinate_names();
    // Collect every output, share subexpressions when the result is not small.
    std::vector<ex> all;
    all.push_back(d.T);
    all.push_back(d.V);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) all.push_back(d.M[a][b]);
    for (int a = 0; a < n; ++a) all.push_back(d.H[a]);
    for (int a = 0; a < n; ++a) all.push_back(d.G[a]);
    for (int a = 0; a < n; ++a) all.push_back(d.D[a]);
    for (const auto& e : d.Q) all.push_back(e);  // the loads' generalized forces, if any
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) all.push_back(d.C[a][b]);
    for (int a = 0; a < n; ++a) all.push_back(d.tau[a]);
    for (const auto& r : d.reactions)  // Newton–Euler: force, moment per link
        for (const auto* v : {&r.force, &r.moment}) all.insert(all.end(), v->begin(), v->end());
    const bool share = options.force_subexpressions || !d.simplified;
    std::vector<ex> out = all;
    if (share) {
        // The fields of d had their rounding noise removed when they were derived.
        const Program p = eliminate_common_subexpressions(all, temporary_prefix(model, "x"), Noise::AlreadyRemoved);
        nlohmann::ordered_json subs = nlohmann::ordered_json::array();
        for (size_t i = 0; i < p.temps.size(); ++i) subs.push_back({p.temps[i].get_name(), str(p.definitions[i])});
        out = p.outputs;
        j["subexpressions"] = subs;
    }
    size_t k = 0;
    j["T"] = str(out[k++]);
    j["V"] = str(out[k++]);
    auto matrix = [&]() {
        nlohmann::ordered_json m = nlohmann::ordered_json::array();
        for (int a = 0; a < n; ++a) {
            nlohmann::ordered_json row = nlohmann::ordered_json::array();
            for (int b = 0; b < n; ++b) row.push_back(str(out[k++]));
            m.push_back(row);
        }
        return m;
    };
    auto vector = [&]() {
        nlohmann::ordered_json v = nlohmann::ordered_json::array();
        for (int a = 0; a < n; ++a) v.push_back(str(out[k++]));
        return v;
    };
    j["M"] = matrix();
    j["H"] = vector();
    j["G"] = vector();
    j["D"] = vector();
    if (!d.Q.empty()) j["Q"] = vector();
    j["C"] = matrix();
    j["tau"] = vector();
    if (!d.reactions.empty()) {
        // Per joint: the force and moment (about the link frame's origin) the parent
        // exerts on the child link, base-frame components.
        nlohmann::ordered_json reactions = nlohmann::ordered_json::array();
        for (size_t l = 0; l < d.reactions.size(); ++l) {
            const Link& link = model.links[l];
            nlohmann::ordered_json r;
            r["joint"] = link.joint.name.empty() ? link.name : link.joint.name;
            r["link"] = link.name;
            r["force"] = {str(out[k]), str(out[k + 1]), str(out[k + 2])};
            r["moment"] = {str(out[k + 3]), str(out[k + 4]), str(out[k + 5])};
            k += 6;
            reactions.push_back(r);
        }
        j["reactions"] = reactions;
    }
    if (!d.centripetal_coefficients.empty()) {
        nlohmann::ordered_json cent = nlohmann::ordered_json::array();
        nlohmann::ordered_json cor = nlohmann::ordered_json::array();
        if (d.simplified) {
            for (int a = 0; a < n; ++a) {
                nlohmann::ordered_json row = nlohmann::ordered_json::array();
                for (int b = 0; b < n; ++b) row.push_back(str(d.centripetal_coefficients[a][b]));
                cent.push_back(row);
                nlohmann::ordered_json crow = nlohmann::ordered_json::array();
                for (const auto& c : d.coriolis_coefficients[a]) crow.push_back(str(c));
                cor.push_back(crow);
            }
            j["centripetal"] = cent;
            j["coriolis"] = cor;
            nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
            for (int a = 0; a < n; ++a)
                for (int b = a + 1; b < n; ++b) pairs.push_back({coords[a], coords[b]});
            j["coriolis_pairs"] = pairs;
        }
    }
}

}  // namespace

std::string emit_json(const Model& model, const Dynamics& d, const JsonOptions& options) {
    // Operands in structural order: the same result, the same text (ginac_syntax.hpp).
    CanonicalOrder order;
    GinacSyntax str(order);
    nlohmann::ordered_json j = model_json(model, d.method, str);
    dynamics_json(j, model, d, options, str);
    if (options.linearization) j["linearization"] = linearization_json(*options.linearization, str);
    if (options.regressor && options.base) j["regressor"] = regressor_json(model, *options.regressor, *options.base, options.adaptive, str);
    return j.dump(2) + "\n";
}

}  // namespace eomgen
