#include "emitters/identification_summary.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"

namespace eomgen {

namespace {

std::string sci(double v, int digits = 3) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(digits) << v;
    return s.str();
}

}  // namespace

std::string identification_summary(const std::string& model_name, const BaseParameters& b, const Identification& id,
                                   const Measurements& data, const std::string& data_label,
                                   const std::vector<std::string>& coordinates, bool weighted) {
    CanonicalOrder order;
    GinacSyntax str(order);
    std::ostringstream out;
    out << "identified " << b.parameters.size() << " base parameters of " << model_name << " from " << data_label
        << ": " << id.samples << " samples, " << id.rows << " equations"
        << (data.qdd_estimated ? " (accelerations by central differences of the velocities: no _ddot columns; first "
                                 "and last rows dropped)"
                               : "")
        << "\n";
    for (size_t k = 0; k < b.parameters.size(); ++k) {
        const int kk = static_cast<int>(k);
        out << "  pi_base" << k + 1 << " = " << str(b.parameters[k]) << ": " << std::setprecision(10)
            << id.estimate[kk] << " +- " << sci(id.std[kk], 2) << " (relative "
            << sci(id.std[kk] / std::abs(id.estimate[kk]), 2) << ")\n";
    }
    out << "condition number " << sci(id.condition_number) << " (columns scaled to unit norm: "
        << sci(id.scaled_condition_number) << ")\n";
    out << "residual RMS " << sci(id.residual_rms) << " (";
    for (size_t i = 0; i < coordinates.size(); ++i) {
        const int ii = static_cast<int>(i);
        out << (i ? ", " : "") << coordinates[i] << " " << sci(id.joint_residual_rms[ii])
            << (weighted ? " weight " + sci(id.joint_weights[ii]) : "");
    }
    out << ")\n";
    return out.str();
}

std::string not_identifiable_text(const std::string& model_name, const BaseParameters& b, const NotIdentifiable& e,
                                  const std::string& data_label) {
    CanonicalOrder order;
    GinacSyntax str(order);
    std::ostringstream out;
    out << "eomgen identify: " << data_label << " does not excite every base parameter of " << model_name
        << ": the stacked regressor has numerical rank " << e.rank << " < " << b.parameters.size()
        << " base parameters, so these enter only in combinations the data leave undetermined "
           "(not identifiable from these data; move every joint, with varied velocities and accelerations):\n";
    for (int k : e.parameters) out << "  pi_base" << k + 1 << " = " << str(b.parameters[static_cast<size_t>(k)]) << "\n";
    return out.str();
}

}  // namespace eomgen
