#include "emitters/regressor_summary.hpp"

#include <fmt/format.h>

#include <sstream>

#include "model/cpp_names.hpp"
#include "simplification/cse.hpp"
#include "simplification/ginac_syntax.hpp"

namespace eomgen {

std::string regressor_summary(const Model& model, const Regressor& r, const BaseParameters& b,
                              const AdaptiveRegressor* adaptive) {
    CanonicalOrder order;
    GinacSyntax str(order);
    std::ostringstream s;
    s << "\nRegressor: tau = Y pi with " << r.standard.size() << " standard parameters, " << b.parameters.size()
      << " base parameters:\n";
    for (size_t k = 0; k < b.parameters.size(); ++k) s << "  pi_base" << k + 1 << " = " << str(b.parameters[k]) << "\n";
    if (!b.assumptions.empty()) {
        s << "  assuming non-zero:";
        for (const auto& a : b.assumptions) s << " " << str(a);
        s << "\n";
    }
    if (!b.exact) s << "  (floating-point coefficients: the model holds floating-point numbers)\n";
    if (b.relation_error > 1e-10)
        s << "  (some of these dependencies hold only to about " << fmt::format("{:.0e}", b.relation_error)
          << " of their terms: decimals in the geometry, such as 3.14159265 typed for pi, make them approximate, and "
             "Y_base pi_base reproduces tau to that order)\n";
    if (adaptive) {
        auto names = [](const std::vector<GiNaC::symbol>& v) {
            std::string out;
            for (const auto& x : v) out += (out.empty() ? "" : ", ") + x.get_name();
            return out;
        };
        s << "Adaptive-control form: Y_r(q, qd, qd_r, qdd_r) pi = Y_r,base pi_base = M qdd_r + C(q, qd) qd_r + G"
          << (has_joint_dissipation(model) ? " + D(qd)" : "") << ", C of Christoffel symbols\n";
        s << "  reference velocities qd_r: " << names(adaptive->qd_r) << "\n";
        s << "  reference accelerations qdd_r: " << names(adaptive->qdd_r) << "\n";
    }
    return s.str();
}

std::string regressor_stats_text(const Model& model, const Regressor& r, const BaseParameters& b, double seconds,
                                 const AdaptiveRegressor* adaptive, double adaptive_seconds) {
    auto count = [&](const ExMatrix& Y) {
        std::vector<GiNaC::ex> all;
        for (const auto& row : Y) all.insert(all.end(), row.begin(), row.end());
        return count_operations(eliminate_common_subexpressions(all, temporary_prefix(model, "y")));
    };
    const OperationCount y = count(r.Y), yb = count(b.Y_base);
    std::ostringstream s;
    s << "  regressor: " << r.standard.size() << " standard, " << b.parameters.size() << " base parameters, "
      << seconds << " s\n";
    s << "    Y: " << y.multiplications << " mul, " << y.additions << " add, " << y.divisions << " div, " << y.calls
      << " calls\n";
    s << "    Y_base: " << yb.multiplications << " mul, " << yb.additions << " add, " << yb.divisions << " div, "
      << yb.calls << " calls\n";
    if (adaptive) {
        const OperationCount yr = count(adaptive->Y), yrb = count(adaptive_base_regressor(*adaptive, b));
        s << "    Y_r (adaptive): " << yr.multiplications << " mul, " << yr.additions << " add, " << yr.divisions
          << " div, " << yr.calls << " calls, " << adaptive_seconds << " s\n";
        s << "    Y_r,base (adaptive): " << yrb.multiplications << " mul, " << yrb.additions << " add, " << yrb.divisions
          << " div, " << yrb.calls << " calls\n";
    }
    return s.str();
}

}  // namespace eomgen
