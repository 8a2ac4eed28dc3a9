// The physical checks on a link's inertial parameters (docs/model-file.md), evaluated at
// the parameters' defaults; shared by the YAML parser and the URDF importer.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

#include "model/model.hpp"

namespace eomgen {

/// The value of `e` at `defaults`, or nullopt when some symbol has no value.
std::optional<double> value_at_defaults(const GiNaC::ex& e, const GiNaC::exmap& defaults);

/// What is wrong with an inertia tensor about the centre of mass, as the end of a
/// sentence starting "inertia of link 'NAME' ", naming the principal moments and the
/// inequality that fails:
///   "is not positive semi-definite: principal moments -1, 1, 3, and -1 < 0 (...)"
///   "breaks the triangle inequality: principal moments 0.0125, 0.066, 0.086, and
///    0.0125 + 0.066 < 0.086 (...)"
/// "" when it is fine or not known numerically.
std::string inertia_problem(const Mat3& inertia, const GiNaC::exmap& defaults);

/// Whether link `link` of `model` only ever turns about its own z axis: every
/// revolute joint between it and the base turns about an axis parallel to that z
/// axis (evaluated at `defaults`; false where a value is not known). Then only its
/// izz enters the dynamics, and a tensor that gives izz alone (a planar model's,
/// PUMA's first link) is complete for it.
bool turns_about_own_z(const Model& model, size_t link, const GiNaC::exmap& defaults);

/// The first link (index into model.links) whose joint moves although nothing moves
/// with it: the link and every link it carries have zero mass and zero inertia at
/// `defaults` and the joint has no rotor, so the mass matrix has a zero row and
/// column (it is singular and q̈ is undetermined). -1 when there is none; a value not
/// known numerically counts as mass.
int massless_moving_link(const Model& model, const GiNaC::exmap& defaults);

/// The message for massless_moving_link's link, without its location.
std::string massless_moving_link_message(const Model& model, int link);

}  // namespace eomgen
