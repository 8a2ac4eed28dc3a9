// Small oscillations about an equilibrium (ME G511 Lecture 24, the cart–spring–
// pendulum example; Goldstein, "Classical Mechanics", ch. 6).
//
// About a point q0 with q̇ = 0 and G(q0) = 0 the equations of motion
//   M(q) q̈ + H(q, q̇) + G(q) + D(q̇) = 0        (no applied torque)
// become, to first order in δq = q − q0 (H is quadratic in q̇, so it drops out),
//   M0 δq̈ + D0 δq̇ + K δq = 0,   M0 = M(q0),   K = ∂G/∂q (q0),   D0 = ∂D/∂q̇ (q̇ = 0)
// (D0 from the joints' viscous damping and viscous friction; Coulomb friction has no
// derivative at q̇ = 0 and is left out). In state space, x = (δq, δq̇), τ the input:
//   ẋ = A x + B τ,   A = [[0, I], [−M0⁻¹K, −M0⁻¹D0]],   B = [[0], [M0⁻¹]].
// Trying δq = v cos(ω t) gives the generalized eigenproblem (K − ω² M0) v = 0:
// the natural frequencies are the roots in λ = ω² of det(K − λ M0) = 0. A singular
// M0 (a massless coordinate, as the lecture's block) lowers the degree of that
// polynomial; each lost root is an infinite frequency (the coordinate follows the
// others instantly). ω² < 0 marks an unstable equilibrium.
// Modal damping: with Φ the M0-normalised mode shapes (Φᵀ M0 Φ = I, Φᵀ K Φ = diag ω²),
// D0 is proportional when Φᵀ D0 Φ is diagonal; then mode k has the damping ratio
// ζ_k = (Φᵀ D0 Φ)_kk / (2 ω_k). Otherwise the modes do not decouple, and the damping
// ratios are those of A's eigenvalues λ = −ζ ω_n ± i ω_n √(1 − ζ²): ζ = −Re λ / |λ|.
#pragma once

#include <ginac/ginac.h>

#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

struct Linearization {
    /// The equilibrium: each coordinate's name and exact value (0 unless --at gave one).
    std::vector<std::pair<std::string, GiNaC::ex>> point;
    /// True: M0, K and the characteristic polynomial are exact and symbolic (small
    /// models). False (results kept as shared graphs): M0 and K are numbers at the
    /// parameters' defaults and only the numeric frequencies are given.
    bool exact = true;
    ExMatrix M0;  // M(q0)
    ExMatrix K;   // ∂G/∂q at q0
    /// det(K − λ M0) as a polynomial in λ = ω², expanded and normalised.
    GiNaC::ex characteristic;
    GiNaC::symbol lambda{"omega2"};
    /// The finite roots λ = ω², exact, when the polynomial has degree ≤ 2 (else empty).
    std::vector<GiNaC::ex> omega2;
    bool symbolic = false;  // whether `omega2` holds the exact roots
    /// ω² at the parameters' defaults, ascending; +infinity for an infinite frequency.
    std::vector<double> omega2_numeric;
    int infinite = 0;  // how many frequencies are infinite (singular M0)

    ExMatrix D0;  // ∂D/∂q̇ at q̇ = 0 (diagonal: viscous damping and friction per joint)
    bool coulomb_left_out = false;  // some joint has Coulomb friction (not in D0)
    /// The state-space matrices (2n × 2n and 2n × n), exact like M0; empty when M0
    /// is singular (no state-space form: a massless coordinate).
    ExMatrix A, B;
    /// Exact damping ratios where every coordinate is its own mode (M0, K and D0
    /// diagonal): per coordinate i with K_ii M0_ii ≠ 0, ω_i² = K_ii / M0_ii and
    /// ζ_i = D0_ii / (2 √(K_ii M0_ii)). Empty otherwise.
    struct ExactMode {
        int coordinate;
        GiNaC::ex omega2, zeta;
    };
    std::vector<ExactMode> exact_modes;

    /// At the parameters' defaults (empty when some parameter has none).
    std::vector<std::vector<double>> M0_numeric, K_numeric, D0_numeric, A_numeric, B_numeric;
    /// The mode shapes, one per entry of omega2_numeric (same order), when M0 is
    /// positive definite: scaled so that the largest component is +1. zeta is the
    /// modal damping ratio (proportional damping, ω² > 0), NaN where not defined.
    struct Mode {
        double omega2;
        std::vector<double> shape;
        double zeta;
    };
    std::vector<Mode> modes;
    /// Whether Φᵀ D0 Φ is diagonal (true for D0 = 0), when `modes` is not empty.
    bool proportional = true;
    /// A's eigenvalues (when A exists), by ascending imaginary part then real part.
    std::vector<std::complex<double>> eigenvalues;
};

/// The damping ratio of one eigenvalue λ of A: −Re λ / |λ| (NaN for λ = 0).
double damping_ratio(std::complex<double> lambda);

/// `lin.characteristic` factored over the rationals where it factors (the elastic
/// pendulum's (m g r − m r² ω²)(k − m ω²)), for printing; as it is otherwise.
GiNaC::ex factored_characteristic(const Linearization& lin);

/// Parses "NAME=VALUE,NAME=VALUE" (values are expressions over the parameters,
/// e.g. theta1=-pi/2) into coordinate values; coordinates not named stay 0. Throws
/// ModelError (no file location) for an unknown name or a bad value.
std::vector<std::pair<std::string, GiNaC::ex>> parse_operating_point(const Model& model, const std::string& spec);

/// Linearizes `d` about `point` (one entry per coordinate, in coordinate order).
/// Throws ModelError when the point is not an equilibrium (G(q0) ≠ 0), naming the
/// coordinates whose generalized force does not vanish.
Linearization linearize(const Model& model, const Dynamics& d,
                        const std::vector<std::pair<std::string, GiNaC::ex>>& point);

/// Numeric generalized eigenvalues λ of K v = λ M0 v (symmetric K and M0, M0 ≥ 0
/// possibly singular), ascending, +infinity for each infinite one. Solved as
/// K⁻¹ M0 v = μ v, λ = 1/μ, when K is invertible, otherwise by QZ.
std::vector<double> generalized_frequencies_squared(const std::vector<std::vector<double>>& K,
                                                    const std::vector<std::vector<double>>& M0);

}  // namespace eomgen
