#include "support/kdl_from_urdf.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <stdexcept>

namespace eomgen::test {

namespace {

KDL::Vector vector(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame frame(const urdf::Pose& p) {
    return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                      vector(p.position));
}

KDL::RigidBodyInertia inertia(const urdf::LinkConstSharedPtr& link) {
    if (!link->inertial) return KDL::RigidBodyInertia();
    const urdf::Inertial& in = *link->inertial;
    const KDL::Frame f = frame(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = f.M(r, c);
    const Eigen::Matrix3d Il = R * I * R.transpose();
    return KDL::RigidBodyInertia(in.mass, f.p,
                                 KDL::RotationalInertia(Il(0, 0), Il(1, 1), Il(2, 2), Il(0, 1), Il(0, 2), Il(1, 2)));
}

KDL::Joint joint(const urdf::JointConstSharedPtr& j) {
    const KDL::Frame origin = frame(j->parent_to_joint_origin_transform);
    const KDL::Vector axis = origin.M * vector(j->axis);
    switch (j->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: return KDL::Joint(j->name, origin.p, axis, KDL::Joint::RotAxis);
        case urdf::Joint::PRISMATIC: return KDL::Joint(j->name, origin.p, axis, KDL::Joint::TransAxis);
        case urdf::Joint::FIXED: return KDL::Joint(j->name, KDL::Joint::None);
        default: throw std::runtime_error("kdl_from_urdf: joint '" + j->name + "' has a type KDL is not given here");
    }
}

}  // namespace

std::unique_ptr<KDL::Tree> kdl_tree_from_urdf(const std::string& path) {
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
    if (!model) throw std::runtime_error("urdfdom cannot parse " + path);
    auto tree = std::make_unique<KDL::Tree>(model->getRoot()->name);
    std::function<void(const urdf::LinkConstSharedPtr&)> add = [&](const urdf::LinkConstSharedPtr& parent) {
        for (const auto& child : parent->child_links) {
            const auto& j = child->parent_joint;
            const KDL::Segment s(child->name, joint(j), frame(j->parent_to_joint_origin_transform), inertia(child));
            if (!tree->addSegment(s, parent->name)) throw std::runtime_error("KDL refused segment " + child->name);
            add(child);
        }
    };
    add(model->getRoot());
    return tree;
}

KdlUrdfChain::KdlUrdfChain(const std::string& path, const std::string& root, const std::string& tip, double g)
    : g_(g) {
    const auto tree = kdl_tree_from_urdf(path);
    if (!tree->getChain(root, tip, chain_)) throw std::runtime_error("no KDL chain " + root + " -> " + tip);
}

Eigen::MatrixXd KdlUrdfChain::mass_matrix(const Eigen::VectorXd& q) const {
    KDL::ChainDynParam dyn(chain_, KDL::Vector(0, 0, -g_));
    KDL::JntArray jq(dof());
    jq.data = q;
    KDL::JntSpaceInertiaMatrix M(dof());
    if (dyn.JntToMass(jq, M) < 0) throw std::runtime_error("ChainDynParam::JntToMass failed");
    return M.data;
}

Eigen::VectorXd KdlUrdfChain::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) const {
    KDL::ChainIdSolver_RNE rne(chain_, KDL::Vector(0, 0, -g_));
    KDL::JntArray jq(dof()), jqd(dof()), jqdd(dof()), tau(dof());
    jq.data = q;
    jqd.data = qd;
    jqdd.data = qdd;
    KDL::Wrenches wrenches(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    if (rne.CartToJnt(jq, jqd, jqdd, wrenches, tau) < 0) throw std::runtime_error("ChainIdSolver_RNE failed");
    return tau.data;
}

Eigen::VectorXd KdlUrdfChain::gravity(const Eigen::VectorXd& q) const {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
    return inverse_dynamics(q, zero, zero);
}

Eigen::VectorXd KdlUrdfChain::coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
    return inverse_dynamics(q, qd, zero) - gravity(q);
}

}  // namespace eomgen::test
