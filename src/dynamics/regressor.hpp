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
// and each parameter's wrench is carried inward to every ancestor joint, projected on
// its axis. The results are plain shared expressions (a DAG); the emitters share
// their subexpressions.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace eomgen {

struct StandardParameter {
    std::string name;      // m1, mcx1, ..., Izz1, Ia1, fv1, fc1, k1 (1-based link number in file order)
    GiNaC::symbol symbol;  // a symbol of that name, for the base parameters' expressions
    GiNaC::ex value;       // its value in the model's parameters (e.g. m2*L2/2 for mcx2)
    int link = 0;          // model link index
};

struct Regressor {
    std::vector<StandardParameter> standard;  // π
    ExMatrix Y;                               // dof × n_standard
};

/// The standard regressor of `model`: Y π = τ of Dynamics (docs/identification.md).
Regressor standard_regressor(const Model& model);

/// The same Y as a straight-line program (outputs: Y by rows), the recursion's
/// quantities and the carried wrenches each a temporary: for code, where a number
/// multiplying a sum would otherwise be distributed over it (baked geometry).
Program standard_regressor_program(const Model& model);

/// The values of π (StandardParameter::value), in order.
ExVector standard_values(const Regressor& r);

}  // namespace eomgen
