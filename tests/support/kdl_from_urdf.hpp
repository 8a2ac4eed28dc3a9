// A KDL tree built straight from urdfdom's parse of a URDF file, independently of
// eomgen's importer (src/model/urdf_import.cpp): the reference the imported models
// are checked against. (The ROS kdl_parser is not packaged for Debian; this is the
// same construction written here.)
//
// Each URDF joint and its child link become one KDL segment: the joint placed by the
// joint's <origin> (KDL::Joint with the axis in the parent frame, as KDL wants), the
// segment's tip frame the child link's frame, and the link's <inertial> as a
// KDL::RigidBodyInertia about the centre of mass, the tensor rotated from the
// inertial frame into the link frame (R I Rᵀ).
#pragma once

#include <Eigen/Dense>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

#include <memory>
#include <string>

namespace eomgen::test {

/// The URDF as a KDL tree rooted at its root link; throws std::runtime_error when
/// urdfdom rejects the file.
std::unique_ptr<KDL::Tree> kdl_tree_from_urdf(const std::string& path);

/// Dynamics of the chain root -> tip of a URDF by KDL's chain solvers (RNE and
/// ChainDynParam), gravity (0, 0, -g).
class KdlUrdfChain {
public:
    KdlUrdfChain(const std::string& path, const std::string& root, const std::string& tip, double g = 9.81);
    int dof() const { return static_cast<int>(chain_.getNrOfJoints()); }
    Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
    Eigen::VectorXd coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;  // H
    Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;                              // G
    Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) const;

private:
    KDL::Chain chain_;
    double g_;
};

}  // namespace eomgen::test
