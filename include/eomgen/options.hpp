// How eomgen::api::derive reads a model and derives its equations of motion
// (docs/library-api.md). The same choices as `eomgen derive MODEL` and its options
// --method, --simplify, --regressor, --adaptive, --linearize, --at, --root, --tip,
// --allow-inconsistent-inertia, --strict-inertia, --lock and --lock-subtree.
#pragma once

#include <string>
#include <vector>

namespace eomgen::api {

/// The derivation (`--method`).
enum class Method {
    Lagrange,     ///< Lagrange–Euler (the default)
    NewtonEuler,  ///< recursive Newton–Euler; the JSON also gets the joint reactions
    /// both: the Lagrange results, and whether the two derivations agree (symbolically
    /// for small models, numerically for all): api::agreement, Result::methods_agree
    Both,
};

/// Whether the result is brought to the lecture's compact form (`--simplify`).
enum class Simplify {
    Auto,    ///< small models (up to 4 dof, or planar chains of up to 7 links) only
    Always,
    Never,   ///< keep shared subexpressions
};

struct Options {
    Method method = Method::Lagrange;
    Simplify simplify = Simplify::Auto;
    /// URDF models only: the link taken as the fixed base ("" = the URDF's root
    /// link), and the link the chain is cut at ("" = keep the whole tree).
    std::string urdf_root;
    std::string urdf_tip;
    /// Inertia tensors that are not physically consistent are a warning, not an error.
    bool allow_inconsistent_inertia = false;
    /// URDF models: a tensor that breaks the triangle inequality is an error (by
    /// default a published description's is a warning).
    bool strict_inertia = false;
    /// Joints made fixed: "JOINT" (at 0) or "JOINT=VALUE" (`--lock`), and links whose
    /// joint and every joint below are made fixed at 0 (`--lock-subtree`).
    std::vector<std::string> locks;
    std::vector<std::string> locked_subtrees;
    /// The inertial-parameter regressor tau = Y pi and the base parameters
    /// (`--regressor`), in the summary, the JSON, the LaTeX document and the C++
    /// header; with `adaptive` also its adaptive-control form (`--adaptive`).
    bool regressor = false;
    bool adaptive = false;
    /// Small oscillations about the equilibrium `linearize_at` (`--linearize --at`:
    /// NAME=VALUE,...; coordinates not named are 0), in the summary, the JSON and the
    /// documents.
    bool linearize = false;
    std::string linearize_at;
};

/// What eomgen::api::cpp_header puts into the generated header (`--bake`, `--namespace`).
struct CppOptions {
    /// Parameters folded into the code as constants: names, "all" or
    /// "non-inertial" (see `eomgen derive --help`). Empty: none.
    std::vector<std::string> bake;
    /// The header's namespace; "" = eom::MODEL_NAME.
    std::string namespace_name;
};

}  // namespace eomgen::api
