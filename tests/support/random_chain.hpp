// Random but deterministic model files (docs/model-file.md) for property tests: serial
// chains and trees with origin/dh/mdh placements, non-unit axes, revolute,
// prismatic and fixed joints, springs and dampers, full inertia tensors, symbolic
// masses and lengths with default values, and an oblique gravity vector.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace eomgen::test {

/// A uniform double in [lo, hi) from one output of `e` (a portable mapping: the
/// standard library's distributions are implementation-defined).
double uniform(std::mt19937& e, double lo, double hi);
/// A uniform integer in [lo, hi] (portable, as above; hi - lo small).
int uniform_int(std::mt19937& e, int lo, int hi);

/// YAML of a random serial chain with `n_joints` moving joints (plus, sometimes,
/// fixed links). The same seed gives the same text on every platform.
std::string random_chain_yaml(unsigned seed, int n_joints);
/// As random_chain_yaml, but each link's `parent:` is a random earlier link or the
/// base, so the model is a tree (for n_joints >= 3 with at least one branch).
std::string random_tree_yaml(unsigned seed, int n_joints);

/// Inertial data of random_cad_chain_yaml: numbers, or one parameter each (with the
/// number as its default value).
enum class CadInertia { Numeric, Symbolic };
/// YAML of a random serial chain as a CAD export writes it: every number with 6 to 8
/// significant digits (0.04362712), unit axes in oblique directions, rpy placements,
/// some prismatic joints and fixed links, standard gravity 9.80665. The inertia
/// tensors are physically consistent (positive definite, triangle inequality).
std::string random_cad_chain_yaml(unsigned seed, int n_joints, CadInertia inertia = CadInertia::Numeric);
/// The same links as a humanoid-shaped tree: branches of `branch` moving joints, the
/// first (a torso) on the base, then alternately one on the torso's last link (an arm,
/// a head) and one on the base (a leg).
std::string random_cad_tree_yaml(unsigned seed, int n_joints, int branch);

}  // namespace eomgen::test
