// The code-generation plan: for every function of the generated code, the
// derivations that can produce it, each as a code-ready straight-line program with
// its operation count, and the one chosen (the fewest operations, the first on
// ties). The emitters of code print the chosen programs and nothing else: they
// never derive, differentiate or choose.
//
// The derivations tried, per function:
//   mass_matrix       Lagrange closed form; composite-rigid-body recursion
//   bias              Lagrange closed form; Newton–Euler recursion at q̈ = 0, no gravity
//   gravity           Lagrange closed form; Newton–Euler recursion at q̇ = q̈ = 0
//   coriolis          Christoffel symbols of the closed-form M (Lagrange); Christoffel
//                     symbols of the composite-rigid-body M, differentiated as a program
//   inverse_dynamics  Lagrange closed form; recursive Newton–Euler
//   forward_dynamics  M and h = H + G + D: Lagrange's together, or the chosen M (the
//                     shared function) with the cheapest h
//   kinetic_energy    Lagrange's T; ½ q̇ᵀ M q̇ over the chosen M (the shared function)
//   potential_energy  Lagrange's V
//   inverse_dynamics_derivatives   every inverse_dynamics candidate, differentiated
//                     as a program by q and qd (forward mode, program_derivative.hpp)
//   forward_dynamics_derivatives   no program of its own: forward_dynamics' M and h,
//                     one Cholesky factorisation, the chosen
//                     inverse_dynamics_derivatives at the solved qdd
// Lagrange's results compete only where they are in closed form (small models);
// kept as shared graphs (large models), they are far larger than the recursions'
// programs and are used only where no recursion provides the function.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "planning/kinematics_plan.hpp"
#include "planning/regressor_plan.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// One derivation of a function's outputs, as a program ready for code.
struct Candidate {
    std::string formulation;  // e.g. "recursive Newton-Euler"
    /// Prepared for code (program_transforms.hpp). With calls_mass_matrix, the
    /// caller's own part: it defines the arguments of the shared M (its sines and
    /// cosines) among its temporaries, and its outputs are those that do not come
    /// from M (forward_dynamics: h; kinetic_energy: T over SharedMassMatrix::entries;
    /// mass_matrix: none).
    Program program;
    /// Of all the code the function runs: with calls_mass_matrix, the shared M's
    /// body included.
    OperationCount operations;
    bool calls_mass_matrix = false;
};

/// M's program as one internal function of the generated code (detail::mass_matrix),
/// called by mass_matrix, forward_dynamics and kinetic_energy where their chosen
/// candidates have calls_mass_matrix. Its sines and cosines (calls of the inputs
/// only) are its arguments, so that a caller computes each once, for M and for its
/// own program (forward_dynamics: h).
struct SharedMassMatrix {
    std::string formulation;               // the M candidate it is made from
    std::vector<GiNaC::symbol> arguments;  // named after their calls: sin_q2, cos_q2, ...
    std::vector<GiNaC::ex> calls;          // arguments[i] = calls[i]
    Program body;                          // outputs: the lower triangle of M by rows
    /// Symbols that stand for the entries of M, in the same order, where a caller's
    /// program reads M's result (kinetic_energy: ½ q̇ᵀ M q̇); 0 for an entry that
    /// is identically 0.
    std::vector<GiNaC::ex> entries;
};

/// The outputs of a function's program, in order:
///   mass_matrix       the lower triangle of M by rows (M00, M10, M11, M20, ...)
///   coriolis          C by rows, n × n
///   bias, gravity, inverse_dynamics   the n entries
///   forward_dynamics  the lower triangle of M, then the n entries of h = H + G + D
///   kinetic_energy, potential_energy  one
///   inverse_dynamics_derivatives  ∂tau/∂q by columns (∂tau_i/∂q_k at k n + i), then
///                     ∂tau/∂qd by columns (at n² + k n + i)
struct FunctionPlan {
    std::string function;  // the generated function's name
    std::vector<Candidate> candidates;
    size_t chosen = 0;
    const Candidate& best() const { return candidates[chosen]; }
};

struct CodePlan {
    Model model;                     // with the baked parameters folded in
    Dynamics lagrange;               // the Lagrange result for `model`
    std::vector<std::string> baked;  // names of the baked parameters, model order
    std::string model_file;          // the model's file name (no directory), "<built-in>" without one
    std::string namespace_name;      // e.g. eom::puma560
    FunctionPlan mass_matrix, bias, gravity, coriolis, inverse_dynamics, forward_dynamics, kinetic_energy,
        potential_energy, inverse_dynamics_derivatives;
    /// inverse_dynamics_derivatives for the C++ header: the forward-mode derivative
    /// two directions per value (paired_derivative.hpp; detail::lanes, one SSE2
    /// register for double), where that takes at most 85% of the operations (each
    /// on a pair) that the chosen candidate takes on scalars. The other targets
    /// write the chosen one.
    struct PairedDerivatives {
        std::string formulation;
        std::vector<std::pair<int, int>> directions;  // PairedProgram::directions
        Candidate candidate;
    };
    std::optional<PairedDerivatives> inverse_dynamics_derivatives_in_pairs;
    /// The chosen M as a function of its sines and cosines (absent without
    /// coordinates). Emitted when more than one function runs it: then
    /// mass_matrix.best() calls it too.
    std::optional<SharedMassMatrix> shared_mass_matrix;
    /// Frame poses, Jacobians, J̇ q̇, the centre of mass and the generalized forces of
    /// external wrenches (planning/kinematics_plan.hpp).
    KinematicsPlan kinematics;
    /// The standard parameters, the regressor and the base parameters
    /// (planning/regressor_plan.hpp), where CodeOptions::regressor asks for them.
    std::optional<RegressorPlan> regressor;
    bool emits_shared_mass_matrix() const { return !mass_matrix.candidates.empty() && mass_matrix.best().calls_mass_matrix; }
    /// The plans in the order of the generated header.
    std::vector<const FunctionPlan*> functions() const;
};

/// A candidate's whole program, the shared M inlined where it calls it: its outputs
/// as FunctionPlan lists them (for checking a candidate, and for emitters that
/// print every function on its own).
Program complete_program(const CodePlan& plan, const FunctionPlan& function, const Candidate& candidate);

struct CodeOptions {
    std::vector<std::string> bake;  // parameter names (resolved) folded in as constants
    std::string namespace_name;     // default eom::NAME
    bool regressor = false;         // plan the regressor functions too (derive --regressor)
    bool adaptive = false;          // and their adaptive-control form (--adaptive)
    /// With nothing baked: the model's regressor and base parameters where the caller
    /// derived them already (not derived again).
    const RegressorResult* regressor_derived = nullptr;
};

/// Plans the code for `model`, whose derivation the caller holds as `derived` (by
/// either method). With nothing baked, a Lagrange `derived` is used as it is;
/// otherwise the (baked) model is derived by Lagrange as `derived` was (simplified
/// or not). The symbolic Newton–Euler and composite-rigid-body programs are built
/// here.
CodePlan plan_code(const Model& model, const Dynamics& derived, const CodeOptions& options = {});

}  // namespace eomgen
