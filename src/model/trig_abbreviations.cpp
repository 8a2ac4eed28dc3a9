#include "model/trig_abbreviations.hpp"

#include <cctype>
#include <functional>
#include <map>
#include <regex>
#include <set>

namespace eomgen {

namespace {

// The coordinates whose names `rest` joins with underscores (phi_theta: phi and
// theta), each at most once; empty when there is no such split. Names may contain
// underscores themselves (left_elbow): every split is tried, the first found taken.
std::vector<GiNaC::ex> split_names(const std::string& rest, const std::map<std::string, GiNaC::ex>& coordinates) {
    std::vector<GiNaC::ex> found;
    std::set<std::string> used;
    std::function<bool(size_t)> from = [&](size_t at) {  // splits rest[at..]
        for (const auto& [name, q] : coordinates) {
            if (used.count(name) || rest.compare(at, name.size(), name) != 0) continue;
            const size_t end = at + name.size();
            const bool last = end == rest.size();
            if (!last && (rest[end] != '_' || end + 1 == rest.size())) continue;
            used.insert(name);
            found.push_back(q);
            if (last || from(end + 1)) return true;
            found.pop_back();
            used.erase(name);
        }
        return false;
    };
    if (!from(0)) found.clear();
    return found;
}

}  // namespace

void add_trig_abbreviations(const Model& model, const std::string& text, GiNaC::symtab& table) {
    // Digits: the coordinate whose name ends in that one digit; when no name ends in
    // a digit (x, theta), the coordinates in model order.
    std::map<char, GiNaC::ex> by_digit;
    std::map<std::string, GiNaC::ex> by_name;
    bool any_digit = false;
    for (int i = 0; i < model.dof(); ++i) {
        const std::string& name = model.coordinate(i).name;
        by_name[name] = model.coordinate(i).q;
        size_t k = name.size();
        while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
        if (k < name.size()) any_digit = true;
        if (k > 0 && name.size() - k == 1) by_digit[name.back()] = model.coordinate(i).q;
    }
    if (!any_digit)
        for (int i = 0; i < model.dof() && i < 9; ++i) by_digit[static_cast<char>('1' + i)] = model.coordinate(i).q;

    auto add = [&](const std::string& name, bool is_sin, const GiNaC::ex& arg) {
        table[name] = is_sin ? GiNaC::sin(arg) : GiNaC::cos(arg);
    };
    static const std::regex digits(R"(\b([SC])([0-9]+)\b)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), digits); it != std::sregex_iterator(); ++it) {
        const std::string name = it->str(0);
        if (table.count(name)) continue;  // a parameter or coordinate of that name
        GiNaC::ex arg = 0;
        bool ok = true;
        std::set<char> seen;
        for (char d : it->str(2)) {
            ok = ok && by_digit.count(d) && seen.insert(d).second;
            if (ok) arg += by_digit[d];
        }
        if (!ok) continue;  // left to parse_expression's "unknown name"
        add(name, it->str(1) == "S", arg);
    }
    // S_phi, C_phi_theta: sin(phi), cos(phi + theta), for any coordinate names.
    static const std::regex names(R"(\b([SC])_([A-Za-z0-9_]+)\b)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), names); it != std::sregex_iterator(); ++it) {
        const std::string name = it->str(0);
        if (table.count(name)) continue;
        const std::vector<GiNaC::ex> parts = split_names(it->str(2), by_name);
        if (parts.empty()) continue;
        GiNaC::ex arg = 0;
        for (const auto& q : parts) arg += q;
        add(name, it->str(1) == "S", arg);
    }
}

}  // namespace eomgen
