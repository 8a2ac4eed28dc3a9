// Baking parameters: a model in which chosen parameters are replaced by their
// default values (exact numbers), so that everything derived from it has those
// constants folded in. The baked parameters disappear from Model::parameters.
//
// Used by `eomgen derive --bake NAMES` for fixed robots: zeros and ones in the
// geometry vanish from the generated code. The substitution itself
// (substitute_into_model) is also what the Newton–Euler program applies to its
// model (NewtonEulerOptions::substitutions).
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

/// The parameters named by a --bake list: "all" (every parameter), "non-inertial"
/// (every parameter that appears in no link's mass, centre of mass or inertia:
/// lengths, angles, gravity, springs, dampers) and plain names, in any mix.
/// Throws std::invalid_argument for an unknown name or a parameter without a
/// default value.
std::vector<std::string> resolve_bake_names(const Model& model, const std::vector<std::string>& names);

/// The parameters that appear in some link's mass, centre of mass or inertia.
std::vector<std::string> inertial_parameters(const Model& model);

/// `model` with `values` substituted into every expression it holds: the links'
/// placements (pre, post), joint axes, springs (stiffness, rest), damping, rotors,
/// friction, masses, centres of mass and inertias, and gravity. Model::parameters
/// and everything else are kept as they are.
Model substitute_into_model(const Model& model, const GiNaC::exmap& values);

/// `model` with the `names` parameters replaced by their exact default values.
Model bake_parameters(const Model& model, const std::vector<std::string>& names);

}  // namespace eomgen
