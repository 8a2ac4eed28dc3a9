// One entry point for every model file format: YAML (docs/model-file.md) or URDF
// (model/urdf_import.hpp), chosen by the file's extension.
#pragma once

#include <string>

#include "model/model.hpp"
#include "model/urdf_import.hpp"

namespace eomgen {

/// True when `path` names a URDF file (extension .urdf, any case).
bool is_urdf_path(const std::string& path);

/// The most moving joints (coordinates) a model may have.
inline constexpr int kMaxCoordinates = 64;

/// load_urdf(path, urdf, options) for a .urdf file, load_model(path, options)
/// otherwise; a root or tip given for a YAML model is a ModelError (they select
/// links of a URDF only), and so are a moving joint that carries no mass and no
/// inertia (massless_moving_link: a singular mass matrix) and more than
/// kMaxCoordinates moving joints (at the first link beyond them). The model's
/// warnings are in Model::warnings.
Model load_any_model(const std::string& path, const UrdfOptions& urdf = {}, const ModelOptions& options = {});

}  // namespace eomgen
