#include "model/model_loader.hpp"

#include <algorithm>
#include <cctype>

#include "model/physical_checks.hpp"

namespace eomgen {

bool is_urdf_path(const std::string& path) {
    const std::string ext = ".urdf";
    if (path.size() < ext.size()) return false;
    std::string tail = path.substr(path.size() - ext.size());
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
    return tail == ext;
}

Model load_any_model(const std::string& path, const UrdfOptions& urdf, const ModelOptions& options) {
    if (!is_urdf_path(path) && (!urdf.root.empty() || !urdf.tip.empty()))
        throw ModelError(SourceLocation{path, 0, 0}, "--root and --tip select links of a URDF model only");
    Model m = is_urdf_path(path) ? load_urdf(path, urdf, options) : load_model(path, options);
    // A bound on the work one file can ask for: the derivation grows faster than n³
    // (12 moving joints take about 20 s), and no arm or humanoid needs more.
    if (m.dof() > kMaxCoordinates) {
        const Link& l = m.links[static_cast<size_t>(m.coordinate_links[kMaxCoordinates])];
        throw ModelError(l.where, "link '" + l.name + "' moves on the model's moving joint number " +
                                      std::to_string(kMaxCoordinates + 1) + " (of " + std::to_string(m.dof()) +
                                      "); eomgen derives models of at most " + std::to_string(kMaxCoordinates) +
                                      " moving joints");
    }
    // The dynamics of a joint that moves nothing are undetermined.
    if (const int l = massless_moving_link(m, m.default_values()); l >= 0)
        throw ModelError(m.links[static_cast<size_t>(l)].where, massless_moving_link_message(m, l));
    return m;
}

}  // namespace eomgen
