// Independent numeric reference dynamics: a plain double recursive Newton–Euler
// over a NumericModel (trees of revolute, prismatic and fixed joints), plus the
// energies computed directly from forward kinematics and link Jacobians.
//
// Textbook: the outward/inward recursion of J. J. Craig, "Introduction to
// Robotics: Mechanics and Control", 3rd ed., §6.5 (eqs. 6.45–6.53), written here
// with all vectors in the world (base) frame as in B. Siciliano et al.,
// "Robotics: Modelling, Planning and Control", §7.5; gravity enters as the base
// acceleration -g (Craig §6.5, "the effect of gravity"). The mass matrix by unit
// accelerations is Walker & Orin's method 1 (see R. Featherstone, "Rigid Body
// Dynamics Algorithms", §6.1).
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "support/numeric_model.hpp"

namespace eomgen::test {

struct LinkPose {
    Eigen::Matrix3d R;            // world rotation of the link frame
    Eigen::Vector3d origin;       // world position of the link frame's origin
    Eigen::Vector3d com;          // world position of the centre of mass
    Eigen::Matrix3d joint_R;      // world rotation of the (moved) joint frame
    Eigen::Vector3d joint_origin; // world position of the (moved) joint frame's origin
    Eigen::Vector3d axis;         // joint axis in world coordinates (unit)
};

/// Per link (model order): world poses at q.
std::vector<LinkPose> forward_kinematics(const NumericModel& m, const Eigen::VectorXd& q);

/// Inverse dynamics tau = M qdd + H + G (gravity when with_gravity), excluding
/// springs, damping and friction. M includes the reflected rotor inertias
/// (r^2 J_m qdd_i at joint i: the rotor as a body spinning at r qd_i, its
/// gyroscopic coupling neglected).
Eigen::VectorXd rne(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                    const Eigen::VectorXd& qdd, bool with_gravity = true);
/// M(q), column i = rne(q, 0, e_i, no gravity).
Eigen::MatrixXd mass_matrix(const NumericModel& m, const Eigen::VectorXd& q);
/// G(q) from gravity only = rne(q, 0, 0).
Eigen::VectorXd gravity(const NumericModel& m, const Eigen::VectorXd& q);
/// H(q, qd) = rne(q, qd, 0, no gravity): centrifugal and Coriolis terms.
Eigen::VectorXd bias(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
/// d/dq of sum 1/2 k (q - rest)^2, i.e. k (q - rest) per sprung joint.
Eigen::VectorXd spring_forces(const NumericModel& m, const Eigen::VectorXd& q);
/// b qd per damped joint.
Eigen::VectorXd damping_forces(const NumericModel& m, const Eigen::VectorXd& qd);
/// b_v qd + f_c tanh(qd / eps) (or f_c sign(qd)) per joint with `friction:`.
Eigen::VectorXd friction_forces(const NumericModel& m, const Eigen::VectorXd& qd);
/// r^2 J_m per coordinate (0 without a rotor): the reflected rotor inertias that M
/// adds on its diagonal (docs/model-file.md), for references without rotors (KDL).
Eigen::VectorXd reflected_inertias(const NumericModel& m);
/// Everything of the JSON result (docs/json-format.md): tau = M qdd + H + G + springs + damping + friction.
Eigen::VectorXd inverse_dynamics_full(const NumericModel& m, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
/// qdd solving inverse_dynamics_full(q, qd, qdd) = tau (needs M non-singular).
Eigen::VectorXd forward_dynamics(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau);

/// Geometric Jacobian (6 x dof: linear velocity of the com on top, angular below,
/// world frame) of link `link`, from forward kinematics.
Eigen::MatrixXd com_jacobian(const NumericModel& m, const Eigen::VectorXd& q, int link);
/// T = sum 1/2 m v_c.v_c + 1/2 w^T I_world w (velocities from the link Jacobians) + 1/2 J_m (r qd)^2 per rotor.
double kinetic_energy(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
/// V = sum -m g.c + sum 1/2 k (q - rest)^2.
double potential_energy(const NumericModel& m, const Eigen::VectorXd& q);

}  // namespace eomgen::test
