// A KDL chain built straight from the RAW `dh:` / `mdh:` keys of a model file, with
// KDL's own conventions, KDL::Frame::DH (standard: Rz(θ) Tz(d) Tx(a) Rx(α)) and
// KDL::Frame::DH_Craig1989 (modified: Rx(α) Tx(a) Rz(θ) Tz(d)). Both other
// references (support/numeric_rne, support/kdl_oracle's kdl_chain) consume the
// pre/post transforms of eomgen's own DH reduction (src/model/model_parser.cpp), so
// a convention bug there would be invisible to them; this one reads the YAML itself
// and evaluates the four numbers of each row at the parameter values.
//
// Standard DH, link i: one segment, joint about (or along) z, tip Frame::DH(a, α, d, θ),
//   so that the tip is the DH link frame i, where com and inertia are given.
// Modified DH, link i: a fixed segment with tip Frame::DH_Craig1989(a, α, d, θ), then
//   the joint about (along) z with an identity tip (Rz(θ) Tz(d) Rz(q) = Rz(θ + q) Tz(d)):
//   the tip is Craig's link frame i.
// The masses, centres of mass and inertias (link-frame values, no convention
// involved) and gravity are those of the NumericModel.
#pragma once

#include <kdl/chain.hpp>

#include <string>

#include "model/model.hpp"
#include "support/numeric_model.hpp"

namespace eomgen::test {

/// True when the YAML file `path` has links and every one is placed by `dh:` or `mdh:`.
bool is_denavit_model(const std::string& path);

/// The chain of the YAML model file `path` (parsed by eomgen as `model`), its rows
/// evaluated at the parameter values of `m` (m.parameters). Throws
/// std::invalid_argument when a link is not placed by dh/mdh or the links do not
/// form a chain. `swap_conventions` reads
/// every dh row as mdh and vice versa: a deliberately wrong chain, for showing that
/// the comparisons would notice a convention mix-up.
KDL::Chain kdl_chain_from_denavit(const std::string& path, const Model& model, const NumericModel& m,
                                  bool swap_conventions = false);

}  // namespace eomgen::test
