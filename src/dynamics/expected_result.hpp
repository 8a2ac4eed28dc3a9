// Hand-derived results checked against a derivation (eomgen check,
// docs/expected-file.md).
//
// An expected-result file is YAML with any of the keys M, C (n×n lists), H, G, D,
// tau (lists of n) and T, V (scalars); any subset of entries, `null` skipping one.
// Each entry is an expression over the model's parameters, coordinates and their
// _dot/_ddot names, with sin/cos or the lecture's abbreviations S1, C12
// (model/trig_abbreviations.hpp). read_expected_results pairs every entry with the
// derived one; check_expected_entry decides whether the two are equal: exactly by
// the trig-canonical form while that stays small, numerically past it.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"

namespace eomgen {

/// One entry of an expected-result file and the derived result it is compared with.
struct ExpectedEntry {
    std::string label;  // M[1][2], tau[1], T (indices from 1)
    GiNaC::ex expected;
    GiNaC::ex derived;
    std::string key;    // M, C, H, G, D, tau, T or V
    int row = -1;       // 0-based; -1 for T and V
    int column = -1;    // 0-based, for M and C
};

/// The text of the expected-result file at `path`. Throws ModelError "cannot read
/// the file" at `path`.
std::string read_expected_file(const std::string& path);

/// The entries of the expected-result file `text` (`file` names it in messages) with
/// the results of `d`, the derivation of `model`, in the order of the file. Throws
/// ModelError at FILE:LINE:COL for YAML syntax, an unknown key, a list of the wrong
/// size, an entry that is not a string and an expression that does not parse.
std::vector<ExpectedEntry> read_expected_results(const Model& model, const Dynamics& d, const std::string& text,
                                                 const std::string& file);

/// Whether an entry's expected and derived results are equal.
struct EntryCheck {
    enum class Outcome {
        Equal,               // the same function (trig_equal)
        Differs,             // `difference` = expected − derived in trig-canonical form
        NumericallyEqual,    // too large to compare symbolically; equal at the random states
        NumericallyDiffers,  // too large to compare symbolically; `largest_relative_difference`
        /// V only: expected − derived is a constant, `difference` (V is defined up to
        /// one: another reference height).
        EqualUpToConstant,
        /// C only: the entry differs from the Christoffel C by `difference` (or
        /// numerically), but its row, given whole, has the same C q̇ = H: another
        /// factorization of H (C is not unique).
        OtherFactorization,
    };
    Outcome outcome = Outcome::Equal;
    GiNaC::ex difference;
    double largest_relative_difference = 0;
    /// C: the entry's row is given whole and gives C q̇ = H (also when the outcome
    /// stays Differs because the Christoffel C is demanded).
    bool row_gives_H = false;
    bool ok() const {
        return outcome == Outcome::Equal || outcome == Outcome::NumericallyEqual ||
               outcome == Outcome::EqualUpToConstant || outcome == Outcome::OtherFactorization;
    }
};

struct CheckOptions {
    /// C passes only as the Christoffel C (otherwise any C with C q̇ = H, row by row).
    bool christoffel = false;
};

/// Compares symbolically (exact for exact data, up to round-off for floating-point
/// data) while the canonical forms stay small; past that (a large model's results
/// are shared graphs), by the largest |expected − derived| / max(1, |derived|) at
/// 100 seeded random states, parameters at their defaults (1 without one), equal
/// when at most 1e-9 (+infinity where either is not finite).
EntryCheck check_expected_entry(const Model& model, const ExpectedEntry& entry);

/// check_expected_entry for each of `entries` (those of read_expected_results for
/// `d`), then what a quantity defined only up to something allows: a V that differs
/// by a constant is EqualUpToConstant; a C entry that differs but whose row is given
/// whole and has the derived C q̇ (= H_i) is OtherFactorization, unless
/// `options.christoffel`.
std::vector<EntryCheck> check_expected_entries(const Model& model, const Dynamics& d,
                                               const std::vector<ExpectedEntry>& entries, const CheckOptions& options = {});

}  // namespace eomgen
