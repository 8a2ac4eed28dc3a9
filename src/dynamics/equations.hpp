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

struct Dynamics {
    std::string method;  // "lagrange" or "newton-euler"
    ExMatrix M;          // n x n, symmetric
    ExVector H;          // centrifugal and Coriolis terms
    ExVector G;          // ∂V/∂q: gravity and springs
    ExVector D;          // dissipative terms (viscous damping b q̇)
    ExMatrix C;          // Christoffel form, H = C q̇, Ṁ − 2C skew-symmetric
    ExVector tau;        // M q̈ + H + G + D
    GiNaC::ex T, V;      // kinetic and potential energy
    /// Lecture 2's form: H_i = Σ_j centripetal[i][j] q̇_j² + Σ_{j<k} coriolis[i][(j,k)] q̇_j q̇_k.
    ExMatrix centripetal;  // n x n
    ExMatrix coriolis;     // n x n(n-1)/2, pairs (j,k) j<k in lexicographic order
    /// True when the results were brought to the canonical compact form (small
    /// models); otherwise they are kept as shared, unexpanded expressions.
    bool simplified = false;
    std::vector<LagrangeSteps> steps;  // filled when simplified
    std::vector<std::pair<std::string, double>> timings;  // phase, seconds
};

/// The index of pair (j,k), j<k, in Dynamics::coriolis columns.
int coriolis_pair_index(int n, int j, int k);

/// Splits H into lecture 2's centripetal and Coriolis coefficient matrices.
void split_centripetal_coriolis(const Model& model, Dynamics& d);

}  // namespace eomgen
