// The generated C++ header (`eomgen derive --cpp FILE`, docs/generated-api.md).
//
// The frame (banner, includes, namespace, Parameters, signatures and their doc
// comments) is templates/cpp_header.hpp.in; this emitter fills in the bodies.
// Each body is a straight-line program: common subexpressions of all the
// function's outputs shared, each sine and cosine computed once, integer powers as
// products, constants folded, zero entries skipped, M's upper half copied from the
// lower. Where more than one derivation yields a function (the Lagrange closed
// form, the symbolic Newton–Euler program, the composite-rigid-body program for
// M), the one with the fewest operations is emitted, and a comment says which.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// Everything the emitter reads; built by derive_cpp_inputs (cpp_inputs.cpp).
struct CppInputs {
    Model model;        // with the baked parameters folded in
    Dynamics lagrange;  // the Lagrange result for `model`
    /// τ = M q̈ + H + G + D by the symbolic Newton–Euler recursion, and the same
    /// without gravity, springs and damping (M q̈ + H); absent when unavailable.
    std::optional<Program> newton_euler_tau;
    std::optional<Program> newton_euler_tau_without_gravity;
    /// The lower triangle of M, rows in order (M00, M10, M11, M20, ...), by the
    /// composite-rigid-body recursion.
    std::optional<Program> composite_rigid_body_mass_matrix;
    std::vector<std::string> baked;  // names of the baked parameters, model order
    std::string model_file;          // named in the banner
    std::string namespace_name;      // e.g. eom::puma560
};

/// Per generated function: which derivation it was made from, and its size.
struct CppFunctionStats {
    std::string function;
    std::string formulation;
    OperationCount operations;
    long temporaries = 0;
};

struct CppCode {
    std::string text;
    std::vector<CppFunctionStats> functions;
};

CppCode emit_cpp(const CppInputs& inputs);

/// Derives what emit_cpp needs: bakes `bake` (resolved names) into `model`,
/// derives Lagrange (reusing `unbaked_lagrange` when nothing is baked), Newton–Euler
/// and composite-rigid-body programs. `model_file` is named in the banner (its file
/// name only, so that the output does not depend on where the model lives);
/// `namespace_name` defaults to eom::NAME.
CppInputs derive_cpp_inputs(const Model& model, const std::vector<std::string>& bake,
                            const Dynamics* unbaked_lagrange, const std::string& namespace_name = "");

}  // namespace eomgen
