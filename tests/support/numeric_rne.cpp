#include "support/numeric_rne.hpp"

#include <stdexcept>
#include <string>

namespace eomgen::test {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

void check_size(const NumericModel& m, const VectorXd& v, const char* what) {
    if (v.size() != m.dof())
        throw std::invalid_argument(std::string(what) + " has size " + std::to_string(v.size()) + ", the model has " +
                                    std::to_string(m.dof()) + " coordinates");
}

double coordinate(const NumericLink& l, const VectorXd& v) { return l.coordinate >= 0 ? v[l.coordinate] : 0.0; }

}  // namespace

std::vector<LinkPose> forward_kinematics(const NumericModel& m, const VectorXd& q) {
    check_size(m, q, "q");
    std::vector<LinkPose> poses(m.links.size());
    for (size_t i = 0; i < m.links.size(); ++i) {
        const NumericLink& l = m.links[i];
        Matrix3d R = Matrix3d::Identity();
        Vector3d p = Vector3d::Zero();
        if (l.parent >= 0) {
            R = poses[l.parent].R;
            p = poses[l.parent].origin;
        }
        // Joint frame: parent · pre.
        Matrix3d RJ = R * l.pre.linear();
        Vector3d pJ = p + R * l.pre.translation();
        const double qi = coordinate(l, q);
        LinkPose& x = poses[i];
        x.axis = RJ * l.axis;
        if (l.type == JointType::Revolute) RJ = RJ * Eigen::AngleAxisd(qi, l.axis).toRotationMatrix();
        if (l.type == JointType::Prismatic) pJ = pJ + x.axis * qi;
        x.joint_R = RJ;
        x.joint_origin = pJ;
        // Link frame: moved joint frame · post.
        x.R = RJ * l.post.linear();
        x.origin = pJ + RJ * l.post.translation();
        x.com = x.origin + x.R * l.com;
    }
    return poses;
}

VectorXd rne(const NumericModel& m, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, bool with_gravity) {
    check_size(m, qd, "qd");
    check_size(m, qdd, "qdd");
    const std::vector<LinkPose> x = forward_kinematics(m, q);
    const size_t n = m.links.size();
    // Outward recursion, world frame. Each body's reference point o_i is its joint
    // point (the moved joint frame's origin, fixed in body i); v, a are that point's
    // velocity and acceleration, w, dw the body's angular velocity and acceleration.
    std::vector<Vector3d> w(n), dw(n), v(n), a(n), F(n), N(n), rc(n);
    const Vector3d a_base = with_gravity ? Vector3d(-m.gravity) : Vector3d::Zero();
    for (size_t i = 0; i < n; ++i) {
        const NumericLink& l = m.links[i];
        Vector3d wp = Vector3d::Zero(), dwp = Vector3d::Zero(), vp = Vector3d::Zero(), ap = a_base;
        Vector3d op = Vector3d::Zero();
        if (l.parent >= 0) {
            wp = w[l.parent];
            dwp = dw[l.parent];
            vp = v[l.parent];
            ap = a[l.parent];
            op = x[l.parent].joint_origin;
        }
        const Vector3d r = x[i].joint_origin - op;  // parent reference point -> this one
        const Vector3d z = x[i].axis;
        const double qdi = coordinate(l, qd), qddi = coordinate(l, qdd);
        // The point of the parent body that coincides with o_i.
        v[i] = vp + wp.cross(r);
        a[i] = ap + dwp.cross(r) + wp.cross(wp.cross(r));
        w[i] = wp;
        dw[i] = dwp;
        if (l.type == JointType::Revolute) {
            w[i] = wp + z * qdi;
            dw[i] = dwp + wp.cross(z * qdi) + z * qddi;
        } else if (l.type == JointType::Prismatic) {
            v[i] += z * qdi;
            a[i] += 2.0 * wp.cross(z * qdi) + z * qddi;
        }
        rc[i] = x[i].com - x[i].joint_origin;
        const Vector3d ac = a[i] + dw[i].cross(rc[i]) + w[i].cross(w[i].cross(rc[i]));
        const Matrix3d Iw = x[i].R * l.inertia * x[i].R.transpose();
        F[i] = l.mass * ac;
        N[i] = Iw * dw[i] + w[i].cross(Iw * w[i]);
    }
    // Inward recursion: f, nm are the force and the moment about o_i that the parent
    // exerts on body i.
    std::vector<Vector3d> f(n, Vector3d::Zero()), nm(n, Vector3d::Zero());
    VectorXd tau = VectorXd::Zero(m.dof());
    for (size_t k = n; k-- > 0;) {
        const NumericLink& l = m.links[k];
        f[k] += F[k];
        nm[k] += N[k] + rc[k].cross(F[k]);
        if (l.coordinate >= 0) {
            tau[l.coordinate] = l.type == JointType::Revolute ? x[k].axis.dot(nm[k]) : x[k].axis.dot(f[k]);
            // The rotor spins at r qd about its own axis; accelerating it takes J_m r qdd at
            // the motor, r times that at the joint (gyroscopic coupling neglected).
            const double rotor_acceleration = l.gear_ratio * coordinate(l, qdd);
            tau[l.coordinate] += l.gear_ratio * (l.rotor_inertia * rotor_acceleration);
        }
        if (l.parent >= 0) {
            const Vector3d d = x[k].joint_origin - x[l.parent].joint_origin;
            f[l.parent] += f[k];
            nm[l.parent] += nm[k] + d.cross(f[k]);
        }
    }
    return tau;
}

MatrixXd mass_matrix(const NumericModel& m, const VectorXd& q) {
    const int n = m.dof();
    MatrixXd M(n, n);
    const VectorXd zero = VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) M.col(i) = rne(m, q, zero, VectorXd::Unit(n, i), false);
    return M;
}

VectorXd gravity(const NumericModel& m, const VectorXd& q) {
    const VectorXd zero = VectorXd::Zero(m.dof());
    return rne(m, q, zero, zero, true);
}

VectorXd bias(const NumericModel& m, const VectorXd& q, const VectorXd& qd) {
    return rne(m, q, qd, VectorXd::Zero(m.dof()), false);
}

VectorXd spring_forces(const NumericModel& m, const VectorXd& q) {
    check_size(m, q, "q");
    VectorXd k = VectorXd::Zero(m.dof());
    for (const auto& l : m.links)
        if (l.has_spring && l.coordinate >= 0) k[l.coordinate] = l.spring_stiffness * (q[l.coordinate] - l.spring_rest);
    return k;
}

VectorXd damping_forces(const NumericModel& m, const VectorXd& qd) {
    check_size(m, qd, "qd");
    VectorXd d = VectorXd::Zero(m.dof());
    for (const auto& l : m.links)
        if (l.coordinate >= 0) d[l.coordinate] = l.damping * qd[l.coordinate];
    return d;
}

VectorXd reflected_inertias(const NumericModel& m) {
    VectorXd r = VectorXd::Zero(m.dof());
    for (const auto& l : m.links)
        if (l.coordinate >= 0) r[l.coordinate] = l.gear_ratio * l.gear_ratio * l.rotor_inertia;
    return r;
}

VectorXd friction_forces(const NumericModel& m, const VectorXd& qd) {
    check_size(m, qd, "qd");
    VectorXd d = VectorXd::Zero(m.dof());
    for (const auto& l : m.links) {
        if (l.coordinate < 0) continue;
        const double v = qd[l.coordinate];
        const double sign = v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
        const double coulomb = l.coulomb_sign ? sign : std::tanh(v / l.friction_smoothing);
        d[l.coordinate] = l.friction_viscous * v + l.friction_coulomb * coulomb;
    }
    return d;
}

VectorXd inverse_dynamics_full(const NumericModel& m, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
    return rne(m, q, qd, qdd, true) + spring_forces(m, q) + damping_forces(m, qd) + friction_forces(m, qd);
}

VectorXd forward_dynamics(const NumericModel& m, const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
    check_size(m, tau, "tau");
    const VectorXd rhs = tau - inverse_dynamics_full(m, q, qd, VectorXd::Zero(m.dof()));
    return mass_matrix(m, q).ldlt().solve(rhs);
}

MatrixXd com_jacobian(const NumericModel& m, const VectorXd& q, int link) {
    const std::vector<LinkPose> x = forward_kinematics(m, q);
    MatrixXd J = MatrixXd::Zero(6, m.dof());
    const Vector3d c = x.at(link).com;
    for (int j = link; j >= 0; j = m.links[j].parent) {
        const NumericLink& l = m.links[j];
        if (l.coordinate < 0) continue;
        const Vector3d z = x[j].axis;
        if (l.type == JointType::Revolute) {
            J.block<3, 1>(0, l.coordinate) = z.cross(c - x[j].joint_origin);
            J.block<3, 1>(3, l.coordinate) = z;
        } else {
            J.block<3, 1>(0, l.coordinate) = z;
        }
    }
    return J;
}

double kinetic_energy(const NumericModel& m, const VectorXd& q, const VectorXd& qd) {
    check_size(m, qd, "qd");
    const std::vector<LinkPose> x = forward_kinematics(m, q);
    double T = 0;
    for (size_t i = 0; i < m.links.size(); ++i) {
        const NumericLink& l = m.links[i];
        const Eigen::VectorXd vw = com_jacobian(m, q, static_cast<int>(i)) * qd;
        const Vector3d vc = vw.head<3>(), w = vw.tail<3>();
        const Matrix3d Iw = x[i].R * l.inertia * x[i].R.transpose();
        T += 0.5 * l.mass * vc.dot(vc) + 0.5 * w.dot(Iw * w);
        if (l.coordinate >= 0) {  // the rotor, spinning at r qd
            const double spin = l.gear_ratio * qd[l.coordinate];
            T += 0.5 * l.rotor_inertia * spin * spin;
        }
    }
    return T;
}

double potential_energy(const NumericModel& m, const VectorXd& q) {
    const std::vector<LinkPose> x = forward_kinematics(m, q);
    double V = 0;
    for (size_t i = 0; i < m.links.size(); ++i) V -= m.links[i].mass * m.gravity.dot(x[i].com);
    for (const auto& l : m.links)
        if (l.has_spring && l.coordinate >= 0) {
            const double e = q[l.coordinate] - l.spring_rest;
            V += 0.5 * l.spring_stiffness * e * e;
        }
    return V;
}

}  // namespace eomgen::test
