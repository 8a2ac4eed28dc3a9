// One entry point for every model file format: YAML (docs/model-file.md) or URDF
// (model/urdf_import.hpp), chosen by the file's extension.
#pragma once

#include <string>

#include "model/model.hpp"
#include "model/urdf_import.hpp"

namespace eomgen {

/// True when `path` names a URDF file (extension .urdf, any case).
bool is_urdf_path(const std::string& path);

/// The most moving joints (coordinates) a model may have, and the most on one
/// chain from the base to a link. The derivation's cost grows with the length of
/// the chains (a serial chain's M, C and H entries are sums over the joints
/// between), far more than with their number: with CAD decimals, a humanoid-shaped
/// tree of 32 joints (chains of at most 10) derives in about 15 s and 0.45 GB, a
/// serial chain of 24 in about 30 s and 0.9 GB on a 2-core machine
/// (bench/derive_scaling.sh). Both are checked after --lock.
inline constexpr int kMaxCoordinates = 128;
inline constexpr int kMaxChainCoordinates = 24;

/// load_urdf(path, urdf, options) for a .urdf file, load_model(path, options)
/// otherwise; a root or tip given for a YAML model is a ModelError (they select
/// links of a URDF only), and so are a moving joint that carries no mass and no
/// inertia (massless_moving_link: a singular mass matrix), more than
/// kMaxCoordinates moving joints (at the first link beyond them) and a chain of
/// more than kMaxChainCoordinates (at the first link that ends one). The model's
/// warnings are in Model::warnings.
Model load_any_model(const std::string& path, const UrdfOptions& urdf = {}, const ModelOptions& options = {});

/// An expansion past the limit (simplification/expansion_budget.hpp) during the work on
/// the model at `model_path` ("" for the built-in model), as an error at that file:
/// `FILE: error: STAGE: expanding one expression would give up to N terms ...`.
ModelError expansion_error_at(const std::string& model_path, const std::exception& too_large);

}  // namespace eomgen
