// The Christoffel symbols of the mass matrix, and from them the matrix C with
// H = C(q, q̇) q̇ and Ṁ − 2C skew-symmetric:
//   Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i),   C_ij = Σ_k Γ_ijk q̇_k.
// One formula for both derivations' C (equations.cpp, over M's expressions) and for
// the generated coriolis() (over the composite-rigid-body program of M).
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <vector>

#include "simplification/cse.hpp"

namespace eomgen {

/// ∂M_ij/∂q_k for coordinates i, j, k (0-based): dM(k, i, j).
using MassMatrixDerivative = std::function<GiNaC::ex(int k, int i, int j)>;

/// Γ_ijk = ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i).
GiNaC::ex christoffel_symbol(const MassMatrixDerivative& dM, int i, int j, int k);

/// C by rows (n × n outputs) from a program whose outputs are the lower triangle of
/// M by rows (M00, M10, M11, M20, ...), differentiated as a program (forward mode,
/// program_derivative.hpp) so that its sharing is kept.
Program christoffel_program(const Program& mass_matrix_lower, const std::vector<GiNaC::symbol>& q,
                            const std::vector<GiNaC::symbol>& qd);

}  // namespace eomgen
