#include "model/model_loader.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "model/input_file.hpp"
#include "model/joint_locks.hpp"
#include "model/physical_checks.hpp"
#include "model/text_location.hpp"

namespace eomgen {

namespace {

bool ends_with_any_case(const std::string& path, const std::string& ext) {
    if (path.size() < ext.size()) return false;
    std::string tail = path.substr(path.size() - ext.size());
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
    return tail == ext;
}

// Where a text's content begins: after a UTF-8 byte-order mark and white space.
size_t content_start(const std::string& text) {
    size_t i = text.compare(0, 3, "\xef\xbb\xbf") == 0 ? 3 : 0;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    return i;
}

}  // namespace

bool is_urdf_path(const std::string& path) { return ends_with_any_case(path, ".urdf"); }

Model load_any_model(const std::string& path, const UrdfOptions& urdf, const ModelOptions& options) {
    // The format by the content: XML is a URDF whatever the file's name (a robot
    // description saved as .xml, a pipe from xacro), unless it is xacro source.
    const std::string text = read_input_file(path, kMaxModelFileBytes, "model file");
    const bool xml = text.compare(content_start(text), 1, "<") == 0;
    if (xml) {
        // (an expanded file keeps its xmlns:xacro: only xacro's elements and
        // substitutions mark its source)
        size_t at = std::min(text.find("<xacro:"), text.find("${"));
        if (at != std::string::npos)
            throw ModelError(location_in_text(path, text, at),
                             "a xacro file, not a URDF: expand it first (xacro FILE > robot.urdf, then derive "
                             "robot.urdf; or eomgen derive <(xacro FILE))");
    }
    if (!xml && (!urdf.root.empty() || !urdf.tip.empty()))
        throw ModelError(SourceLocation{path, 0, 0}, "--root and --tip select links of a URDF model only");
    Model m = xml || is_urdf_path(path) ? parse_urdf(text, path, urdf, options) : parse_model(text, path, options);
    lock_joints(m, options);
    // A bound on the work one file can ask for (model_loader.hpp).
    if (m.dof() > kMaxCoordinates) {
        const Link& l = m.links[static_cast<size_t>(m.coordinate_links[kMaxCoordinates])];
        throw ModelError(l.where, "link '" + l.name + "' moves on the model's moving joint number " +
                                      std::to_string(kMaxCoordinates + 1) + " (of " + std::to_string(m.dof()) +
                                      "); eomgen derives models of at most " + std::to_string(kMaxCoordinates) +
                                      " moving joints (--lock JOINT or --lock-subtree LINK fix some of them)");
    }
    // Links come after their parents: one pass counts the moving joints from the base.
    std::vector<int> chain(m.links.size(), 0);
    for (size_t i = 0; i < m.links.size(); ++i) {
        const Link& l = m.links[i];
        chain[i] = (l.parent < 0 ? 0 : chain[static_cast<size_t>(l.parent)]) + (l.joint.type == JointType::Fixed ? 0 : 1);
        if (chain[i] > kMaxChainCoordinates)
            throw ModelError(l.where, "link '" + l.name + "' is " + std::to_string(chain[i]) +
                                          " moving joints from the base; eomgen derives chains of at most " +
                                          std::to_string(kMaxChainCoordinates) +
                                          " moving joints from the base to a link (the derivation's cost grows with "
                                          "the length of a chain; --lock JOINT or --lock-subtree LINK fix some of them)");
    }
    // The dynamics of a joint that moves nothing are undetermined.
    if (const int l = massless_moving_link(m, m.default_values()); l >= 0) {
        const Link& link = m.links[static_cast<size_t>(l)];
        throw ModelError(link.where, massless_moving_link_message(m, l) + "; to derive the rest, lock it (--lock " +
                                         (link.joint.source_name.empty() ? link.joint.name : link.joint.source_name) +
                                         ")");
    }
    return m;
}

ModelError expansion_error_at(const std::string& model_path, const std::exception& too_large) {
    return ModelError({model_path.empty() ? "<built-in>" : model_path, 0, 0},
                      std::string(too_large.what()) +
                          "; the model's formulas multiply out beyond what a derivation can hold (give long "
                          "formulas as parameters with values)");
}

}  // namespace eomgen
