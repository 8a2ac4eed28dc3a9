// A second, independent reference: the NumericModel rebuilt as an Orocos KDL
// chain (or tree), with KDL's own Newton–Euler and dynamic-parameter solvers.
//
// Each model link becomes two KDL segments:
//   "<link>_pre": fixed joint, tip frame `pre`  (parent frame -> joint frame),
//   "<link>":     the joint about/along `axis` (KDL::Joint(origin 0, axis, RotAxis or
//                 TransAxis); Fixed for a fixed link), tip frame `post`, and the link's
//                 inertia. KDL wants the RigidBodyInertia in the segment's tip frame
//                 (cog and rotational inertia about the cog); the tip frame is the link
//                 frame, where the model gives com and inertia, so they pass unchanged.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

#include <memory>
#include <string>
#include <vector>

#include "support/numeric_model.hpp"

namespace eomgen::test {

/// The model as a KDL chain; throws std::invalid_argument when it is not a chain.
KDL::Chain kdl_chain(const NumericModel& m);
/// The model as a KDL tree rooted at "base" (works for chains too), joints numbered
/// in model coordinate order. Beware: copying a KDL::Tree (copy constructor or
/// assignment) re-adds the segments depth-first and so RENUMBERS the joints; hence
/// the pointer.
std::unique_ptr<KDL::Tree> kdl_tree(const NumericModel& m);

/// KDL solvers for one model, built once. Chains use ChainIdSolver_RNE and
/// ChainDynParam; trees use TreeIdSolver_RNE (M by unit accelerations, H and G by
/// zero accelerations). Gravity is the model's gravity vector. Excludes springs and
/// damping, like rne(). Throws std::runtime_error when a KDL solver reports an error.
class KdlOracle {
public:
    explicit KdlOracle(const NumericModel& m);
    /// KDL's chain solvers on a chain built elsewhere (e.g. kdl_chain_from_denavit),
    /// gravity in the base frame; link_frames() is then empty.
    KdlOracle(const KDL::Chain& chain, const Eigen::Vector3d& gravity);
    ~KdlOracle();
    KdlOracle(const KdlOracle&) = delete;
    KdlOracle& operator=(const KdlOracle&) = delete;

    bool is_chain() const { return chain_mode_; }
    int dof() const { return dof_; }
    Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) const;
    Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
    Eigen::VectorXd coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;  // H
    Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;                              // G
    /// World pose of every model link's frame (model order), by KDL's forward kinematics.
    std::vector<Eigen::Isometry3d> link_frames(const Eigen::VectorXd& q) const;

    /// Frame `frame`: the model's links in order, then its extra frames (NumericModel::frames).
    /// Pose base <- frame, by ChainFkSolverPos_recursive (trees: the segments composed).
    Eigen::Matrix4d frame_pose(const Eigen::VectorXd& q, int frame) const;
    /// 6 × dof: the linear velocity of the frame's origin, then the angular velocity,
    /// base axes: ChainJntToJacSolver (trees: TreeJntToJacSolver), whose reference point
    /// is the link frame's origin, moved to the extra frame's origin by changeRefPoint.
    Eigen::MatrixXd frame_jacobian(const Eigen::VectorXd& q, int frame) const;
    /// J̇ q̇ of the same (hybrid representation), by ChainJntToJacDotSolver (trees: on
    /// the tree's chain base -> link); an extra frame adds α × d + ω × (ω × d).
    Eigen::VectorXd frame_jacobian_dot_qd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int frame) const;
    /// Inverse dynamics with external wrenches: column k of `wrenches` (6 × links) is
    /// (force; moment about the link frame's origin) acting on link k, base axes; KDL
    /// receives it in the link's segment frame.
    Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                     const Eigen::MatrixXd& wrenches) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::vector<std::string> link_names_;
    std::vector<NumericFrame> frames_;
    bool chain_mode_ = true;
    int dof_ = 0;
};

/// One-shot wrappers (build a KdlOracle each call).
Eigen::VectorXd kdl_inverse_dynamics(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd);
Eigen::MatrixXd kdl_mass_matrix(const NumericModel& m, const Eigen::VectorXd& q);
Eigen::VectorXd kdl_coriolis(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
Eigen::VectorXd kdl_gravity(const NumericModel& m, const Eigen::VectorXd& q);

}  // namespace eomgen::test
