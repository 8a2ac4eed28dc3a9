#include "simplification/program_derivative.hpp"


#include "simplification/cse.hpp"

namespace eomgen {

using GiNaC::ex;

std::vector<std::vector<ex>> differentiate_shared(const std::vector<ex>& outputs,
                                                  const std::vector<GiNaC::symbol>& variables) {
    const Program p = eliminate_common_subexpressions(outputs, "__diff");
    // The derivatives are new temporaries over the program's ones (value numbering
    // in symbol space); the whole is inlined once at the end. Forming them as
    // expressions directly would multiply out GiNaC's numeric factors level by
    // level and lose the sharing.
    std::vector<GiNaC::symbol> temps = p.temps;
    std::vector<ex> definitions = p.definitions;
    std::vector<std::vector<ex>> in_symbols(variables.size());
    for (size_t k = 0; k < variables.size(); ++k) {
        std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> d;  // temporary, its derivative
        auto chain = [&](const ex& e) {
            ex r = e.diff(variables[k]);
            for (const auto& [t, dt] : d)
                if (e.has(t)) r += e.diff(t) * dt;
            return r;
        };
        for (size_t i = 0; i < p.temps.size(); ++i) {
            const ex di = chain(p.definitions[i]);
            if (di.is_zero()) continue;
            GiNaC::symbol dt("__dd" + std::to_string(temps.size()));
            temps.push_back(dt);
            definitions.push_back(di);
            d.emplace_back(p.temps[i], dt);
        }
        for (const auto& o : p.outputs) in_symbols[k].push_back(chain(o));
    }
    const auto no_pattern = GiNaC::subs_options::no_pattern;
    GiNaC::exmap value;
    for (size_t i = 0; i < temps.size(); ++i) value[temps[i]] = definitions[i].subs(value, no_pattern);
    std::vector<std::vector<ex>> result(variables.size());
    for (size_t k = 0; k < variables.size(); ++k)
        for (const auto& e : in_symbols[k]) result[k].push_back(e.subs(value, no_pattern));
    return result;
}

}  // namespace eomgen
