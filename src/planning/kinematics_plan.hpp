// The code plan of the generated kinematics (docs/generated-api.md): per named
// frame (the links' frames in file order, then the model's extra frames) a program
// for its pose, one for its Jacobian and one for J̇ q̇; one for the centre of mass of
// the whole system; and one for the generalized forces of external wrenches on the
// links, Σ_k J_kᵀ f_k. Each is straight-line code with its common subexpressions
// shared (a program per frame: a frame's function runs only what that frame needs);
// and, for the functions that give every frame at once, one program of all frames'
// poses and one of all frames' Jacobians, shared across the frames.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

/// One frame's programs. Outputs:
///   pose             R by rows (9), then the origin p (3): base <- frame
///   jacobian         column by column: v (3), then ω (3) per coordinate, base axes
///   jacobian_dot_qd  J̇ q̇: the origin's acceleration (3), then the angular (3)
struct FramePrograms {
    std::string name;
    Program pose, jacobian, jacobian_dot_qd;
};

/// A program for every frame at once: of two derivations, the one with fewer
/// operations (the first on ties): the common subexpressions of all the frames'
/// closed forms together, and the outward recursion of kinematics/frame_recursion.hpp.
struct AllFrames {
    Program program;
    std::string formulation;
    std::string other_formulation;  // the one not chosen, and its cost
    OperationCount other_operations;
};

struct KinematicsPlan {
    int n_links = 0;
    std::vector<FramePrograms> frames;  // n_links link frames, then the extra frames
    /// Every frame's pose (12 outputs per frame, as FramePrograms::pose) and every
    /// frame's Jacobian (6 dof per frame, as FramePrograms::jacobian), in frame order.
    AllFrames all_poses, all_jacobians;
    /// The centre of mass (3 outputs); absent when the model has no mass at all.
    std::optional<Program> center_of_mass;
    /// The wrench on link k is (wrench_inputs[6k .. 6k+2]; wrench_inputs[6k+3 .. 6k+5]):
    /// force, then moment about the link frame's origin, base axes.
    std::vector<GiNaC::symbol> wrench_inputs;
    /// Σ_k J_kᵀ f_k (dof outputs), over q, the parameters and wrench_inputs.
    Program wrench_forces;
};

/// Plans the kinematics of `model`; temporaries are named as prepare_for_code names
/// them (`prefix`, avoiding `taken`).
KinematicsPlan plan_kinematics(const Model& model, const std::string& prefix, const std::set<std::string>& taken);

/// The total of a program's operations over all frames' programs of one kind
/// (for the statistics).
OperationCount operations_of(const std::vector<FramePrograms>& frames, Program FramePrograms::*which);

}  // namespace eomgen
