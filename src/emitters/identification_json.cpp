#include "emitters/identification_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "simplification/canonical_order.hpp"
#include "simplification/ginac_syntax.hpp"

namespace eomgen {

std::string identification_json(const BaseParameters& b, const Identification& id, const Measurements& data,
                                const std::vector<std::string>& coordinates) {
    CanonicalOrder order;
    GinacSyntax str(order);
    nlohmann::ordered_json j, base = nlohmann::ordered_json::array();
    for (size_t k = 0; k < b.parameters.size(); ++k) {
        const int kk = static_cast<int>(k);
        base.push_back({{"expression", str(b.parameters[k])},
                        {"estimate", id.estimate[kk]},
                        {"std", id.std[kk]},
                        {"relative_std", id.std[kk] / std::abs(id.estimate[kk])}});
    }
    j["base"] = base;
    j["condition_number"] = id.condition_number;
    j["residual_rms"] = id.residual_rms;
    j["scaled_condition_number"] = id.scaled_condition_number;
    j["samples"] = id.samples;
    j["equations"] = id.rows;
    j["accelerations"] = data.qdd_estimated ? "central differences of the velocities" : "from the data";
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (size_t i = 0; i < coordinates.size(); ++i) {
        const int ii = static_cast<int>(i);
        joints.push_back(
            {{"name", coordinates[i]}, {"weight", id.joint_weights[ii]}, {"residual_rms", id.joint_residual_rms[ii]}});
    }
    j["joints"] = joints;
    j["sigma"] = id.sigma;
    return j.dump(2) + "\n";
}

}  // namespace eomgen
