// The base inertial parameters: the minimal set of linear combinations of the
// standard parameters (regressor.hpp) that determine τ, with their regressor:
//   τ = Y π = Y_base π_base,   π_base = π_I + B π_D,
// where I are the independent columns of Y and D the others (each D column is a
// combination of I columns with coefficients that depend on the geometry only).
//
// Method (docs/identification.md): numeric rank with exact reconstruction.
//  1. Y is evaluated at many random states with random values of every model
//     parameter (generic geometry) and stacked; scanning the columns link by link
//     (within a link: inertia tensor, first moments, mass; the joints' parameters
//     last), a column is independent when it is not (to a relative 1e-7) in the span
//     of the independent columns scanned before it (Gram–Schmidt with
//     re-orthogonalisation). So the inertias of links nearer the base absorb the
//     masses and first moments of their successors, as in the grouping rules of
//     Gautier & Khalil.
//  2. Each dependent column's numeric coefficients give its support S (the
//     independent columns it involves). The coefficients are then solved exactly:
//     Y is evaluated at states with rational sines and cosines (Pythagorean triples),
//     exactly, keeping every model parameter a symbol; |S| rows with a non-singular
//     block are picked numerically and the |S|×|S| system solved by GiNaC.
//  3. Verified: at further exact states Y_d − Y_S β vanishes identically in the model
//     parameters (and numerically at the random states); otherwise an error. With
//     floating-point geometry, numerically: to 1e-6 of the size of its terms (a
//     dependency that decimals make approximate, below step 1's 1e-7, passes, and
//     BaseParameters::relation_error says how approximate).
// Floating-point numbers next to symbols in the geometry: step 2's coefficients are
// fitted as polynomials of degree ≤ 2 in the symbols of Y instead (least squares over
// random values of those symbols, checked at others), and verified numerically.
// Genericity: the result holds for all parameter values except where a denominator
// of a coefficient vanishes (BaseParameters::assumptions lists those denominators) or
// where the geometry is special in a way the random values are not (e.g. a length
// that the model lets be zero making more parameters unidentifiable).
#pragma once

#include <ginac/ginac.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/regressor.hpp"

namespace eomgen {

struct BaseParameters {
    std::vector<int> independent;  // columns of Y (indices into Regressor::standard) kept, ascending
    /// π_base, each a linear combination of the standard parameters' symbols
    /// (StandardParameter::symbol): π_base[k] = π[independent[k]] + Σ_d β π[d].
    ExVector parameters;
    ExMatrix Y_base;  // dof × n_base: the columns `independent` of Y
    /// Expressions in the model parameters assumed non-zero (the coefficients' denominators).
    ExVector assumptions;
    /// Whether the coefficients are exact (rational or symbolic); false when the model
    /// holds floating-point numbers, which make them floating-point too.
    bool exact = true;
    /// With floating-point geometry: the largest error, relative to the size of its
    /// terms, with which a dependent column's relation Y_d = Y_S β holds at the check
    /// states (rounding, about 1e-15, or more where decimals make a dependency only
    /// approximate: 3.14159265 typed for pi gives about 1e-9); 0 when exact.
    double relation_error = 0;
};

/// Thrown when the reconstruction cannot be verified (should not happen; the message says where).
class BaseParameterError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

BaseParameters base_parameters(const Model& model, const Regressor& r);

/// The base parameters' values in the model's parameters (π_base with π = standard_values).
ExVector base_values(const Regressor& r, const BaseParameters& b);

}  // namespace eomgen
