#include "model/model.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <sstream>

namespace eomgen {

using GiNaC::ex;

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

std::string Model::couplings_text() const {
    std::string out;
    for (const Link& l : links) {
        if (!l.joint.mimic) continue;
        const Coupling& c = *l.joint.mimic;
        // Numbers as the file writes them: an integer, else the shortest decimal.
        auto number = [](const GiNaC::ex& e) {
            const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e));
            if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_integer())
                return GiNaC::ex_to<GiNaC::numeric>(e).to_long() == 0 ? std::string("0") : std::to_string(GiNaC::ex_to<GiNaC::numeric>(e).to_long());
            std::array<char, 64> buf{};
            const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v.to_double());
            return std::string(buf.data(), r.ptr);
        };
        std::string rhs = c.multiplier.is_equal(1) ? "" : c.multiplier.is_equal(-1) ? "-" : number(c.multiplier) + "*";
        rhs += c.leader;
        if (!c.offset.is_zero()) {
            const bool negative = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(c.offset)).is_negative();
            rhs += (negative ? " - " : " + ") + number(negative ? ex(-c.offset) : c.offset);
        }
        out += (out.empty() ? "" : ", ") + l.joint.name + " = " + rhs;
    }
    return out;
}

std::vector<std::string> Model::coordinate_names() const {
    std::vector<std::string> names;
    for (int i = 0; i < dof(); ++i) names.push_back(coordinate(i).name);
    return names;
}

int Model::coordinate_index(int link) const {
    for (size_t i = 0; i < coordinate_links.size(); ++i)
        if (coordinate_links[i] == link) return static_cast<int>(i);
    return -1;
}

JointDrive Model::drive(int link) const {
    const Joint& j = links[static_cast<size_t>(link)].joint;
    if (j.type == JointType::Fixed) return {};
    if (j.mimic) return {coordinate_index(j.mimic->leader_link), j.mimic->multiplier};
    return {coordinate_index(link), 1};
}

std::vector<int> Model::moving_joints_to_base(int link) const {
    std::vector<int> out;
    for (int i = link; i >= 0; i = links[static_cast<size_t>(i)].parent)
        if (links[static_cast<size_t>(i)].joint.type != JointType::Fixed) out.push_back(i);
    return out;
}

void Model::index_coordinates() {
    coordinate_links.clear();
    for (size_t i = 0; i < links.size(); ++i)
        if (links[i].joint.type != JointType::Fixed && !links[i].joint.mimic)
            coordinate_links.push_back(static_cast<int>(i));
}

bool Model::has_couplings() const {
    for (const Link& l : links)
        if (l.joint.mimic) return true;
    return false;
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
