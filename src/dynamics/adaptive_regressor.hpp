// The adaptive-control (Slotine–Li) form of the regressor: with reference velocities
// q̇_r and accelerations q̈_r (q̇_r = q̇_d − Λ q̃ in Slotine & Li's controller),
//   Y_r(q, q̇, q̇_r, q̈_r) π = M(q) q̈_r + C(q, q̇) q̇_r + G(q) + D(q̇),
// with the same standard parameters π as the standard regressor (regressor.hpp) and
// C the Christoffel-symbol factorization (christoffel.hpp: C_ij = Σ_k Γ_ijk q̇_k, the
// one that makes Ṁ − 2C skew-symmetric). The joints' terms: Ia on q̈_r (the rotor
// inertia is part of M), viscous and Coulomb friction on the measured q̇ (D(q̇) is the
// friction the arm has, compensated as it is), springs on q − rest (part of G).
//
// Derivation: the Newton–Euler recursion in its linear form, run with two velocities
// (in the manner of Niemeyer & Slotine, "Performance in adaptive manipulator control",
// IJRR 10(2), 1991): ω from q̇, ω_r from q̇_r, the accelerations from q̈_r and gravity. With the Christoffel C, C(q, q̇) q̇_r = Σ_jk Γ_ijk q̇_j q̇_r,k is the
// symmetric bilinear form of the quadratic H(q, q̇) = C(q, q̇) q̇ (Γ_ijk = Γ_ikj), so
// every product of two velocity-linear quantities x·y of the ordinary recursion
// (ω × q̇_i z, [ω×]², ω × (I ω)) is replaced by its polarization ½(x·y_r + x_r·y):
//   ω̇_i  = R ω̇_p + ½(ω_p × q̇_r,i z + ω_r,p × q̇_i z) + q̈_r,i z,
//   P_ab = ½(ω_a ω_r,b + ω_r,a ω_b) in place of ω_a ω_b (U = [ω̇×] + P − tr(P) E),
//   n(I) = I ω̇ + ½(ω × I ω_r + ω_r × I ω),
// (carried as ω_r / 2, so that no factor ½ is multiplied out at each product), and the
// unit wrenches and the inward pass (linear) are the standard regressor's. Each column of Y_r is so
// M_j q̈_r + C_j q̇_r + G_j with M_j = ∂Y_j/∂q̈ and C_j the Christoffel matrix of M_j,
// at about the standard regressor's cost. With q̇_r = q̇ and q̈_r = q̈, Y_r = Y.
//
// The base form: each column of Y_r is the same linear image of the column of Y
// (q̈ → q̈_r and the polarization, linear over functions of q), so the dependent
// columns are the same combinations of the independent ones, and
// Y_r,base = the columns BaseParameters::independent of Y_r, with the same π_base
// (tests/adaptive_regressor_test.cpp checks it numerically).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

struct AdaptiveRegressor {
    /// Per coordinate i (model.coordinate(i).name NAME): q̇_r,i named NAME_dot_r and
    /// q̈_r,i named NAME_ddot_r (with underscores appended to `_r` in the unlikely case
    /// that a name of the model is taken).
    std::vector<GiNaC::symbol> qd_r, qdd_r;
    /// dof × n_standard, the columns of Regressor::standard; expressions in q, q̇
    /// (Model::q(), qd()), qd_r, qdd_r and the model's parameters.
    ExMatrix Y;
};

/// The adaptive-control form of `r` (standard_regressor(model)), its wrenches and
/// joint axes meeting in the order `form` says (the same Y_r). With `symbols_of`, in
/// its q̇_r and q̈_r symbols (another form of the same Y_r, in the same symbols).
AdaptiveRegressor adaptive_regressor(const Model& model, const Regressor& r,
                                     RegressorForm form = RegressorForm::CarriedWrenches,
                                     const AdaptiveRegressor* symbols_of = nullptr);

/// The same Y_r (in the symbols of `symbols_of`) as a straight-line program (outputs:
/// Y_r by rows), the recursion's quantities each a temporary, as
/// standard_regressor_program.
Program adaptive_regressor_program(const Model& model, const Regressor& r, const AdaptiveRegressor& symbols_of,
                                   RegressorForm form);

/// Y_r,base: dof × n_base, the columns `b.independent` of a.Y (Y_r,base π_base = Y_r π).
ExMatrix adaptive_base_regressor(const AdaptiveRegressor& a, const BaseParameters& b);

}  // namespace eomgen
