// The derivation documents' plan: what the LaTeX and the HTML document show beyond
// the results, derived here so that their emitters only print (each with its own
// section functions, called in one order by print_sections, so that neither lacks a
// section), every expression already in the form printed. A Lagrange derivation
// shows each link's energies (link_energy.hpp) and the Lagrangian; a Newton–Euler
// derivation shows each link's angular velocity and acceleration and the
// acceleration of its centre of mass, then the parent's reaction force and moment
// (Dynamics::reactions); with the regressor, the base parameters as combinations of
// the standard ones. Steps are shown for small models in closed form only (at most
// kMaxStepsDof coordinates); otherwise the documents give the results.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/linearize.hpp"
#include "dynamics/link_energy.hpp"
#include "model/model.hpp"
#include "planning/regressor_plan.hpp"

namespace eomgen {

/// The largest number of coordinates for which the document shows the steps.
constexpr int kMaxStepsDof = 3;

/// One link's motion in the Newton–Euler steps: base-frame components, each in
/// trig-canonical form.
struct LinkMotion {
    Vec3 omega;         // angular velocity ω_i
    Vec3 omega_dot;     // angular acceleration ω̇_i
    Vec3 acceleration;  // acceleration of the centre of mass v̇_ci
    Vec3 force, moment;  // the parent's reaction force f_p,i and moment n_p,i on the link
};

/// One term of a base parameter: `coefficient` times the standard parameter `name`
/// (m1, mcx1, ..., Regressor::standard).
struct ParameterTerm {
    GiNaC::ex coefficient;
    std::string name;
};

/// The document's section on the inertial parameters (`--regressor`).
struct RegressorDocument {
    size_t standard_parameters = 0;  // how many
    /// Each base parameter as its terms, in the order of the standard parameters
    /// (a fixed order, whatever GiNaC's).
    std::vector<std::vector<ParameterTerm>> base;
    /// Expressions in the model's parameters that the base parameters assume non-zero.
    ExVector assumptions;
    bool adaptive = false;  // the adaptive-control form is shown (`--adaptive`)
    bool damped = false;    // the model has joint damping or friction (D in that form)
};

struct DocumentPlan {
    /// Lagrange steps: one entry per link, model order; empty when not shown.
    std::vector<LinkEnergy> energies;
    /// Newton–Euler steps: one entry per link, model order; empty when not shown.
    std::vector<LinkMotion> motion;
    /// With the Lagrange steps: the Lagrangian T − V, trig-canonical.
    GiNaC::ex lagrangian;
    /// The model's loads in base axes (trig-canonical when d is simplified), for the
    /// virtual-work step; empty without loads.
    std::vector<AppliedLoad> loads;
    /// The inertial parameters, when the regressor was derived.
    std::optional<RegressorDocument> regressor;
    bool shows_lagrange_steps() const { return !energies.empty(); }
    bool shows_newton_euler_steps() const { return !motion.empty(); }
};

/// True when the Lagrange steps of `d` are shown: a closed-form derivation of at
/// most kMaxStepsDof coordinates with its literal steps kept.
bool latex_shows_steps(const Model& model, const Dynamics& d);

/// What the document of `d` (derived from `model`) shows beyond the results; with
/// `regressor`, the section on the inertial parameters too.
DocumentPlan plan_document(const Model& model, const Dynamics& d, const RegressorResult* regressor = nullptr);

/// That section alone.
RegressorDocument plan_regressor_document(const Model& model, const RegressorResult& regressor);

/// The derivation document's sections in their order, which each of its emitters
/// (LaTeX, HTML) prints with its own section functions, found by argument-dependent
/// lookup beside its writer type: model_section(w) (links, joints, parameters,
/// coordinates); newton_euler_section(w, plan.motion) for a Newton–Euler derivation,
/// else links_section(w, plan.energies) when the plan has every link's energies and
/// lagrange_section(w, lagrangian) (the plan's Lagrangian with the steps, else null),
/// each preceded by loads_section(w, plan.loads) for a model
/// with loads; results_section(w) (M, H, G, D and the centripetal and
/// Coriolis coefficients); linearize_section(w, *lin) when `lin` is not null;
/// regressor_section(w, *plan.regressor) when the plan has the inertial parameters.
template <class Writer>
void print_sections(Writer& w, const Model& model, const Dynamics& d, const DocumentPlan& plan, const Linearization* lin) {
    model_section(w);
    if (d.method == Method::NewtonEuler) {
        if (!plan.loads.empty()) loads_section(w, plan.loads);
        newton_euler_section(w, plan.motion);
    } else {
        const bool steps = plan.energies.size() == model.links.size();
        if (steps) links_section(w, plan.energies);
        if (!plan.loads.empty()) loads_section(w, plan.loads);
        lagrange_section(w, steps ? &plan.lagrangian : nullptr);
    }
    results_section(w);
    if (lin) linearize_section(w, *lin);
    if (plan.regressor) regressor_section(w, *plan.regressor);
}

/// The name of a quantity on the left of a document equation, for each emitter to
/// write in its markup: kernel (a letter, or a Greek letter's name such as "omega"),
/// with a dot above (a time derivative), a subscript and a power.
struct EquationLabel {
    std::string kernel;
    std::string subscript;
    bool dot = false;
    int power = 1;
};

/// The equations of link k's (1-based) energies as the document shows them: the
/// centre of mass x_ck, y_ck, z_ck, its velocity, v_ck^2 and the nonzero angular
/// velocity components omega_kx... (when the link has mass or inertia), then T_k, V_k.
std::vector<std::pair<EquationLabel, GiNaC::ex>> link_energy_equations(const LinkEnergy& e, int k);

/// The velocity pair (j, k), j < k, of each column of Dynamics::coriolis_coefficients.
std::vector<std::pair<int, int>> coriolis_pairs(int n);

/// One equation of the centripetal/Coriolis form: h_ij, c_ip or gamma_i (j unused).
struct CoefficientEquation {
    enum Kind { Centripetal, Coriolis, Gravity } kind;
    int i, j;
    GiNaC::ex value;
};
/// The document's coefficient equations in order (every h_ij, then c_ip, row by row,
/// then gamma_i = G_i); above kMaxStepsDof coordinates the zero h and c are left
/// out and counted in `zeros`.
std::vector<CoefficientEquation> coefficient_equations(const Dynamics& d, int n, int& zeros);

}  // namespace eomgen
