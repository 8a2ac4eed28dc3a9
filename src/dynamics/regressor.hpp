// The standard inertial-parameter regressor: the dynamics are linear in the links'
// inertial parameters and in the joints' rotor inertias, friction coefficients and
// spring constants,
//   τ = M q̈ + H + G + D = Y(q, q̇, q̈) π,
// with π per link in file order (fixed links included): m, m·cx, m·cy, m·cz, Ixx, Ixy,
// Ixz, Iyy, Iyz, Izz (the inertia tensor's elements about the link frame's origin,
// link axes, the same sign convention as the model's `inertia`), then, per joint that
// has them, Ia (the reflected rotor inertia r² J_m), fv (viscous coefficient: damping
// plus the friction's b_v), fc (Coulomb coefficient), k (spring stiffness).
//
// Y comes from the Newton–Euler recursion in its linear form (Atkeson, An & Hollerbach,
// "Estimation of inertial parameters of manipulator loads and links", IJRR 5(3), 1986;
// Khalil & Dombre, "Modeling, Identification and Control of Robots", §12.3): the
// outward pass (link_motion.hpp) gives each link's ω, ω̇ and origin acceleration a;
// the link's wrench about its origin is then linear in its ten parameters,
//   f = m a + U (m c),   n = I_o ω̇ + ω × (I_o ω) + (m c) × a,   U = [ω̇×] + [ω×]²,
// and each parameter's wrench is projected on the axis of every ancestor joint i,
//   Y_i = z_i · (n + (o_j − M_i) × f)   (revolute),   z_i · f   (prismatic),
// in one of two orders (RegressorForm, the same Y): the ten wrenches carried inward
// through each joint to joint i, or joint i's axis and moment arm carried outward into
// link j's frame (u = z_i, v = z_i × (o_j − M_i), Y_i = u · n + v · f: six numbers per
// pair of a link and an ancestor joint in place of sixty), as in Khalil & Dombre's
// customized regressor. The results are plain shared expressions (a DAG); the
// emitters share their subexpressions.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/link_motion.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

struct StandardParameter {
    std::string name;      // m1, mcx1, ..., Izz1, Ia1, fv1, fc1, k1 (1-based link number in file order)
    GiNaC::symbol symbol;  // a symbol of that name, for the base parameters' expressions
    GiNaC::ex value;       // its value in the model's parameters (e.g. m2*L2/2 for mcx2)
    int link = 0;          // model link index
};

/// The order in which each link's parameter wrenches meet its ancestor joints' axes.
enum class RegressorForm {
    CarriedWrenches,  // each wrench carried inward, joint by joint, projected on each axis it reaches
    ProjectedAxes,    // each ancestor joint's axis and moment arm carried outward into the link's frame
};

struct Regressor {
    std::vector<StandardParameter> standard;  // π
    ExMatrix Y;                               // dof × n_standard
};

/// The standard regressor of `model`: Y π = τ of Dynamics (docs/identification.md).
Regressor standard_regressor(const Model& model, RegressorForm form = RegressorForm::CarriedWrenches);

/// The same Y as a straight-line program (outputs: Y by rows), the recursion's
/// quantities and the carried wrenches (or axes) each a temporary: for code, where a
/// number multiplying a sum would otherwise be distributed over it (baked geometry).
Program standard_regressor_program(const Model& model, RegressorForm form = RegressorForm::CarriedWrenches);

/// The values of π (StandardParameter::value), in order.
ExVector standard_values(const Regressor& r);

// The linear form's building blocks, shared with the adaptive-control form
// (adaptive_regressor.hpp), which runs them on its own motion.

/// A wrench on a link: link-frame components, the moment about the link frame's origin.
struct LinkWrench {
    Vec3 f, n;
};
/// A link's wrenches per unit of each of its ten parameters, in π's order
/// (m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz).
using UnitWrenches = std::array<LinkWrench, 10>;

/// The unit wrenches of a link whose origin accelerates by `a` (gravity included),
/// with `spin`'s U = [ω̇×] + [ω×]², angular acceleration `wd`, and `gyroscopic(E)` the
/// moment ω × (E ω) of a symmetric tensor E:
///   m: (a, 0),   m·c_k: (U e_k, e_k × a),   I_ab: (0, E_ab ω̇ + gyroscopic(E_ab)).
/// `keep` keeps each wrench (a temporary of a program, or the plain expression).
UnitWrenches unit_wrenches(const Vec3& a, const Spin& spin, const Vec3& wd,
                           const std::function<Vec3(const Mat3&)>& gyroscopic, const Keep& keep = Keep(nullptr));

/// Y from each link's unit wrenches (`unit(i)` for link i), projected on the axis of
/// every ancestor joint (`frames` from the outward pass) in the order `form` says,
/// then the joints' own columns: Ia on `rotor_acceleration` (q̈, or q̈_r), fv on q̇,
/// fc on tanh(q̇/ε) or csgn(q̇), k on q − rest.
/// `keep` keeps the carried wrenches (or axes).
Regressor regressor_from_wrenches(const Model& model, const std::vector<JointFrames>& frames,
                                  const std::function<UnitWrenches(size_t)>& unit, const ExVector& rotor_acceleration,
                                  const Keep& keep = Keep(nullptr),
                                  RegressorForm form = RegressorForm::CarriedWrenches);

}  // namespace eomgen
