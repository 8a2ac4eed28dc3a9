#include "model/trig_abbreviations.hpp"

#include <cctype>
#include <map>
#include <regex>
#include <set>

namespace eomgen {

void add_trig_abbreviations(const Model& model, const std::string& text, GiNaC::symtab& table) {
    std::map<char, GiNaC::ex> by_digit;
    for (int i = 0; i < model.dof(); ++i) {
        const std::string& name = model.coordinate(i).name;
        size_t k = name.size();
        while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
        if (k > 0 && name.size() - k == 1) by_digit[name.back()] = model.coordinate(i).q;
    }
    static const std::regex abbreviation(R"(\b([SC])([0-9]+)\b)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), abbreviation); it != std::sregex_iterator(); ++it) {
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
        table[name] = it->str(1) == "S" ? GiNaC::sin(arg) : GiNaC::cos(arg);
    }
}

}  // namespace eomgen
