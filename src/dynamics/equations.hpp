// The derived equations of motion of a model, as the emitters read them:
//   tau = M(q) q̈ + H(q, q̇) + G(q) + D(q̇),   H = C(q, q̇) q̇.
// Emitters never re-derive: everything they print comes from here.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/model.hpp"

namespace eomgen {

using ExVector = std::vector<GiNaC::ex>;
using ExMatrix = std::vector<std::vector<GiNaC::ex>>;

/// Per coordinate, the literal Lagrange steps (kept for small models only).
struct LagrangeSteps {
    GiNaC::ex dL_dqd;      // ∂L/∂q̇_i
    GiNaC::ex ddt_dL_dqd;  // d/dt ∂L/∂q̇_i
    GiNaC::ex dL_dq;       // ∂L/∂q_i
    GiNaC::ex tau;         // their difference
};

/// The derivation a Dynamics comes from.
enum class Method { Lagrange, NewtonEuler };

/// The method's name in the outputs (the JSON's "method", --stats, --method both):
/// "lagrange" or "newton-euler".
const std::string& method_name(Method method);

struct Dynamics {
    Method method = Method::Lagrange;
    ExMatrix M;          // n x n, symmetric
    ExVector H;          // centrifugal and Coriolis terms, H = C q̇
    ExVector G;          // ∂V/∂q: gravity and springs
    ExVector D;          // dissipative terms (viscous damping b q̇)
    ExMatrix C;          // the Coriolis matrix in Christoffel form: H = C q̇, Ṁ − 2C skew-symmetric
                         // (what the generated coriolis() returns)
    ExVector Q;          // generalized forces of the model's loads (generalized_forces.hpp); empty without loads
    ExVector tau;        // M q̈ + H + G + D − Q
    GiNaC::ex T, V;      // kinetic and potential energy
    /// Lecture 2's coefficients of H (not the matrix C):
    ///   H_i = Σ_j centripetal_coefficients[i][j] q̇_j² + Σ_{j<k} coriolis_coefficients[i][(j,k)] q̇_j q̇_k.
    /// The JSON's "centripetal" and "coriolis" (docs/json-format.md).
    ExMatrix centripetal_coefficients;  // n x n
    ExMatrix coriolis_coefficients;     // n x n(n-1)/2, pairs (j,k) j<k in lexicographic order (coriolis_pair_index)
    /// True when the results were brought to the canonical compact form (small
    /// models); otherwise they are kept as shared, unexpanded expressions.
    bool simplified = false;
    std::vector<LagrangeSteps> steps;  // filled when simplified
    /// Newton–Euler only: per link (model link order), the force and moment the
    /// parent exerts on the link, base-frame components, moment about the link
    /// frame origin.
    struct Reaction {
        Vec3 force;
        Vec3 moment;
    };
    std::vector<Reaction> reactions;
    std::vector<std::pair<std::string, double>> timings;  // phase, seconds
};

/// Removes the rounding noise of floating-point model data from every result of d
/// (inexact_numbers.hpp), in one walk over their shared graph. Both derivations end
/// with it, so that what the emitters count and write is the same in every run.
void remove_rounding_noise(Dynamics& d);

/// The index of the velocity pair (j,k), j<k, among the columns of
/// Dynamics::coriolis_coefficients.
int coriolis_pair_index(int n, int j, int k);

/// From d.M (shared by both derivations): C_ij = Σ_k Γ_ijk q̇_k with the Christoffel
/// symbols Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i), so that Ṁ − 2C is
/// skew-symmetric, and lecture 2's coefficients centripetal_coefficients[i][j] = Γ_ijj
/// and coriolis_coefficients[i][(j,k)] = 2 Γ_ijk (j < k). In trig_canonical form
/// when d.simplified, within `budget` (trig_terms' max_terms: TrigFormTooLarge).
void christoffel_terms(const Model& model, Dynamics& d, size_t budget = 0);

/// Actuators and friction (joint keys `rotor`, `friction`, `damping`: docs/model-file.md),
/// defined here once for both derivations and the programs built from them.
///
/// The reflected inertia r² J_m of the joint's rotor (0 without one); it adds
/// r² J_m q̈_i to τ_i, i.e. to M_ii (rotor gyroscopic coupling neglected).
GiNaC::ex reflected_inertia(const Joint& joint);
/// The joint's dissipative generalized force at velocity `qd`:
///   b q̇ (damping) + b_v q̇ + f_c tanh(q̇/ε) (smooth) or + f_c csgn(q̇) (sign).
GiNaC::ex joint_dissipation(const Joint& joint, const GiNaC::ex& qd);
/// Whether some joint of `model` has a dissipative force (D(q̇) is not 0).
bool has_joint_dissipation(const Model& model);
/// Adds the reflected rotor inertias to the diagonal of d.M and sets d.D from
/// joint_dissipation, for a derivation whose M does not contain them yet.
void add_actuator_terms(const Model& model, Dynamics& d);
/// How Coulomb friction is written, e.g. "Coulomb friction: smooth, f_c tanh(qdot/eps)",
/// one line per model used; "" when no joint has Coulomb friction.
std::string coulomb_friction_statement(const Model& model);

/// V = −Σ_i m_i g·c_i + Σ ½ k (q − rest)² (gravity and springs), c_i the centres
/// of mass of `kin` (kinematics/kinematics.hpp; forward_kinematics(model)).
struct Kinematics;
GiNaC::ex potential_energy(const Model& model, const Kinematics& kin);

}  // namespace eomgen
