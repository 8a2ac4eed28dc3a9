// Bounds on a YAML model file, checked on the parser's events before any node tree
// is built or walked: a hostile file must not crash eomgen or make it
// walk a graph exponentially larger than the text ("billion laughs").
#pragma once

#include <string>

namespace eomgen {

/// The limits of a model file's first YAML document.
struct YamlLimits {
    int max_depth = 64;           ///< nesting of mappings and lists, aliases expanded
    long max_nodes = 200000;      ///< nodes, every alias counted as the nodes it stands for
};

/// Throws ModelError at the offending node of `text` (file `file`) when an alias
/// refers to a node that contains it (a cycle), or when the document, aliases
/// expanded, is nested deeper or has more nodes than `limits` allow.
/// YAML syntax errors are left to yaml-cpp (YAML::ParserException).
void check_yaml_limits(const std::string& text, const std::string& file, const YamlLimits& limits = {});

}  // namespace eomgen
