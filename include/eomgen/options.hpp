// How eomgen::api::derive reads a model and derives its equations of motion
// (docs/library-api.md). The same choices as `eomgen derive MODEL` and its options
// --method, --simplify, --root, --tip and --allow-inconsistent-inertia.
#pragma once

#include <string>
#include <vector>

namespace eomgen::api {

/// The derivation (`--method`).
enum class Method {
    Lagrange,     ///< Lagrange–Euler (the default)
    NewtonEuler,  ///< recursive Newton–Euler; the JSON also gets the joint reactions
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
