#include "model/model.hpp"

#include <algorithm>
#include <sstream>

namespace eomgen {

std::string located_message(const SourceLocation& where, const std::string& kind, const std::string& message) {
    std::ostringstream s;
    s << (where.file.empty() ? "<input>" : where.file);
    if (where.line > 0) s << ":" << where.line << ":" << where.column;
    s << ": " << kind << ": " << message;
    return s.str();
}

std::string ModelWarning::text() const { return located_message(where, "warning", message); }

std::string Model::renamed_text() const {
    std::string out;
    auto add = [&](const char* kind, const std::string& source, const std::string& name) {
        if (!source.empty()) out += (out.empty() ? "" : ", ") + std::string(kind) + " '" + source + "' is " + name;
    };
    for (const Link& l : links) {
        add("link", l.source_name, l.name);
        add("joint", l.joint.source_name, l.joint.name);
    }
    return out;
}

int Model::coordinate_index(int link) const {
    for (size_t i = 0; i < coordinate_links.size(); ++i)
        if (coordinate_links[i] == link) return static_cast<int>(i);
    return -1;
}

const Parameter* Model::find_parameter(const std::string& n) const {
    for (const auto& p : parameters)
        if (p.name == n) return &p;
    return nullptr;
}

GiNaC::exmap Model::default_values(const std::vector<std::string>* names) const {
    GiNaC::exmap m;
    for (const auto& p : parameters) {
        if (!p.value) continue;
        if (names && std::find(names->begin(), names->end(), p.name) == names->end()) continue;
        m[p.symbol] = p.exact_value;
    }
    return m;
}

std::vector<GiNaC::symbol> Model::q() const {
    std::vector<GiNaC::symbol> v;
    for (int l : coordinate_links) v.push_back(links[l].joint.q);
    return v;
}

std::vector<GiNaC::symbol> Model::qd() const {
    std::vector<GiNaC::symbol> v;
    for (int l : coordinate_links) v.push_back(links[l].joint.qd);
    return v;
}

std::vector<GiNaC::symbol> Model::qdd() const {
    std::vector<GiNaC::symbol> v;
    for (int l : coordinate_links) v.push_back(links[l].joint.qdd);
    return v;
}

Parameter standard_gravity_parameter(const std::string& doc) {
    Parameter g;
    g.name = "g";
    g.symbol = GiNaC::symbol("g");
    g.value = 9.81;
    g.exact_value = GiNaC::numeric(981, 100);
    g.doc = doc;
    return g;
}

GiNaC::symtab Model::symbols() const {
    GiNaC::symtab t;
    for (const auto& p : parameters) t[p.name] = p.symbol;
    for (int l : coordinate_links) {
        const Joint& j = links[l].joint;
        t[j.name] = j.q;
        t[j.name + "_dot"] = j.qd;
        t[j.name + "_ddot"] = j.qdd;
    }
    return t;
}

std::vector<GiNaC::ex> Model::expressions() const {
    std::vector<GiNaC::ex> out;
    for_each_expression(*this, [&](const GiNaC::ex& e) { out.push_back(e); });
    return out;
}

}  // namespace eomgen
