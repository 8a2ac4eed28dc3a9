// The step-by-step derivation document of `eomgen derive --latex` (and --pdf), laid
// out as a textbook would (ME G511 Lecture 24, NPTEL Cobots week 6 lecture 27):
//   1. the model: links, joints, parameters; the generalized coordinates;
//   2. per link: centre-of-mass position, velocity, v², T_i, V_i;
//   3. the Lagrangian; per coordinate ∂L/∂q̇_i, d/dt ∂L/∂q̇_i, ∂L/∂q_i, τ_i;
//   4. M, H, G in matrix form in the lecture's abbreviations (S_1, C_{12});
//   5. lecture 2's form: generalized inertia matrix, centripetal and Coriolis
//      matrices, gravity vector;
//   6. with --linearize, the small oscillations;
//   7. with --regressor, the inertial parameters: the base parameters and (with
//      --adaptive) the adaptive-control form.
// Sections 2–3 print the per-link quantities of the document plan
// (planning/document_plan.hpp) and Dynamics::steps; they are shown for simplified
// models of at most 3 coordinates, otherwise the document says that the
// intermediate steps are left out. Long sums are broken
// into aligned rows (LatexNotation::rows) so that nothing overflows the line.
// The frame (preamble) is templates/latex_document.tex, embedded at build time
// (emitters/templates.hpp).
#pragma once

#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/linearize.hpp"
#include "model/model.hpp"
#include "planning/document_plan.hpp"

namespace eomgen {

/// The complete LaTeX document of `d`, derived from `model`; `plan` is
/// plan_document(model, d[, regressor]), whose inertial parameters (when it has them)
/// make the section on the base parameters and its subsection on the adaptive-control
/// form. `lin` adds the small-oscillation section when not null.
std::string emit_latex(const Model& model, const Dynamics& d, const DocumentPlan& plan,
                       const Linearization* lin = nullptr);

}  // namespace eomgen
