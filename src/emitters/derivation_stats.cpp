#include "emitters/derivation_stats.hpp"

#include <sstream>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

std::string derivation_stats_text(const Model& model, const Dynamics& d, double load_seconds) {
    std::ostringstream s;
    s << "stats for " << model.name << " (" << model.dof() << " dof, " << method_name(d.method)
      << (d.simplified ? ", simplified" : ", shared subexpressions") << ")\n";
    s << "  time: model " << load_seconds * 1e3 << " ms";
    for (const auto& [phase, t] : d.timings) s << "; " << phase << " " << t * 1e3 << " ms";
    s << "\n";
    const int n = model.dof();
    auto report = [&](const std::string& name, const std::vector<GiNaC::ex>& es) {
        const Program p = eliminate_common_subexpressions(es);
        const OperationCount c = count_operations(p);
        s << "  " << name << ": " << c.multiplications << " mul, " << c.additions << " add, " << c.divisions
          << " div, " << c.calls << " calls (" << p.temps.size() << " shared subexpressions)\n";
    };
    std::vector<GiNaC::ex> M, H(d.H), G(d.G), tau(d.tau);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) M.push_back(d.M[i][j]);
    report("M (lower triangle)", M);
    report("H", H);
    report("G", G);
    report("tau", tau);
    report("T", {d.T});
    report("V", {d.V});
    return s.str();
}

std::string cpp_stats_text(const CppCode& code) {
    std::ostringstream s;
    s << "  generated C++ (per function):\n";
    for (const auto& f : code.functions)
        s << "    " << f.function << ": " << f.operations.multiplications << " mul, " << f.operations.additions
          << " add, " << f.operations.divisions << " div, " << f.operations.calls << " calls, " << f.temporaries
          << " temporaries (" << f.formulation << ")\n";
    return s.str();
}

}  // namespace eomgen
