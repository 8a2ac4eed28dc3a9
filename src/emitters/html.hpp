// The derivation document as one self-contained HTML page (`eomgen derive --html`):
// the same sections and equations as the LaTeX document (emitters/latex.hpp) — the
// model, the per-link steps the document plan shows, the Lagrangian and the Lagrange
// equations (or the Newton–Euler balances), M, H, G (and D), the centripetal and
// Coriolis coefficients and, with --linearize, the small oscillations, with
// --regressor the inertial parameters (and --adaptive their adaptive-control form) — with the
// equations as MathML in the lecture notation (emitters/mathml_notation.hpp). No
// scripts, fonts or style sheets are loaded: the style is inline and responsive
// (templates/html_document.html), and each equation scrolls sideways in its own
// box on a narrow screen. Each result equation's box has an id: M11, H1, G1, D1,
// h11, c11, gamma1 (1-based indices), with --linearize M0-11, K11, D0-11, and with
// --regressor pib1, pib2, ... (the base parameters).
#pragma once

#include <string>

#include "dynamics/equations.hpp"
#include "dynamics/linearize.hpp"
#include "model/model.hpp"
#include "planning/document_plan.hpp"

namespace eomgen {

/// The complete HTML document of `d`, derived from `model`; `plan` is
/// plan_document(model, d[, regressor]). `lin` adds the small-oscillation section
/// when not null.
std::string emit_html(const Model& model, const Dynamics& d, const DocumentPlan& plan,
                      const Linearization* lin = nullptr);

}  // namespace eomgen
