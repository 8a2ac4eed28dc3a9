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

Model substitute_into_model(const Model& model, const GiNaC::exmap& values) {
    if (values.empty()) return model;
    Model out = model;
    for_each_expression(out, [&](ex& e) { e = e.subs(values); });
    return out;
}

Model bake_parameters(const Model& model, const std::vector<std::string>& names) {
    if (names.empty()) return model;
    Model out = substitute_into_model(model, model.default_values(&names));
    out.parameters.clear();
    for (const auto& p : model.parameters)
        if (std::find(names.begin(), names.end(), p.name) == names.end()) out.parameters.push_back(p);
    return out;
}

}  // namespace eomgen
