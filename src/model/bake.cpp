#include "model/bake.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace eomgen {

using GiNaC::ex;

namespace {

void collect_symbols(const ex& e, std::set<std::string>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        out.insert(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
        return;
    }
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

ex baked(const ex& e, const GiNaC::exmap& m) { return e.subs(m); }
Vec3 baked(const Vec3& v, const GiNaC::exmap& m) { return {baked(v[0], m), baked(v[1], m), baked(v[2], m)}; }
Mat3 baked(const Mat3& a, const GiNaC::exmap& m) { return {baked(a[0], m), baked(a[1], m), baked(a[2], m)}; }
Transform baked(const Transform& t, const GiNaC::exmap& m) { return {baked(t.R, m), baked(t.p, m)}; }

}  // namespace

std::vector<std::string> inertial_parameters(const Model& model) {
    std::set<std::string> used;
    for (const auto& link : model.links) {
        collect_symbols(link.mass, used);
        for (const auto& c : link.com) collect_symbols(c, used);
        for (const auto& row : link.inertia)
            for (const auto& c : row) collect_symbols(c, used);
    }
    std::vector<std::string> out;
    for (const auto& p : model.parameters)
        if (used.count(p.name)) out.push_back(p.name);
    return out;
}

std::vector<std::string> resolve_bake_names(const Model& model, const std::vector<std::string>& names) {
    std::set<std::string> chosen;
    const std::vector<std::string> inertial = inertial_parameters(model);
    for (const auto& n : names) {
        if (n.empty()) continue;
        if (n == "all") {
            for (const auto& p : model.parameters) chosen.insert(p.name);
        } else if (n == "non-inertial") {
            for (const auto& p : model.parameters)
                if (std::find(inertial.begin(), inertial.end(), p.name) == inertial.end()) chosen.insert(p.name);
        } else if (model.find_parameter(n)) {
            chosen.insert(n);
        } else {
            throw std::invalid_argument("--bake: '" + n + "' is not a parameter of model " + model.name);
        }
    }
    std::vector<std::string> out;  // model order, for determinism
    for (const auto& p : model.parameters) {
        if (!chosen.count(p.name)) continue;
        if (!p.value) throw std::invalid_argument("--bake: parameter '" + p.name + "' has no default value");
        out.push_back(p.name);
    }
    return out;
}

Model bake_parameters(const Model& model, const std::vector<std::string>& names) {
    if (names.empty()) return model;
    const GiNaC::exmap values = model.default_values(&names);
    Model out = model;
    out.parameters.clear();
    for (const auto& p : model.parameters)
        if (std::find(names.begin(), names.end(), p.name) == names.end()) out.parameters.push_back(p);
    out.gravity = baked(model.gravity, values);
    for (auto& link : out.links) {
        link.pre = baked(link.pre, values);
        link.post = baked(link.post, values);
        link.mass = baked(link.mass, values);
        link.com = baked(link.com, values);
        link.inertia = baked(link.inertia, values);
        link.joint.axis = baked(link.joint.axis, values);
        if (link.joint.spring_stiffness) link.joint.spring_stiffness = baked(*link.joint.spring_stiffness, values);
        link.joint.spring_rest = baked(link.joint.spring_rest, values);
        if (link.joint.damping) link.joint.damping = baked(*link.joint.damping, values);
        if (link.joint.rotor) {
            link.joint.rotor->inertia = baked(link.joint.rotor->inertia, values);
            link.joint.rotor->gear_ratio = baked(link.joint.rotor->gear_ratio, values);
        }
        if (link.joint.friction) {
            link.joint.friction->viscous = baked(link.joint.friction->viscous, values);
            link.joint.friction->coulomb = baked(link.joint.friction->coulomb, values);
            link.joint.friction->smoothing = baked(link.joint.friction->smoothing, values);
        }
    }
    return out;
}

}  // namespace eomgen
