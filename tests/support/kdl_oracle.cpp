#include "support/kdl_oracle.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <map>
#include <stdexcept>
#include <string>

namespace eomgen::test {

namespace {

KDL::Vector kvec(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::Frame kframe(const Eigen::Isometry3d& x) {
    const Eigen::Matrix3d& R = x.linear();
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                      kvec(x.translation()));
}

// The two segments of link l.
std::pair<KDL::Segment, KDL::Segment> segments(const NumericLink& l) {
    KDL::Segment pre(l.name + "_pre", KDL::Joint(l.name + "_pre_fixed", KDL::Joint::Fixed), kframe(l.pre));
    KDL::Joint joint(l.name + "_fixed", KDL::Joint::Fixed);
    if (l.type == JointType::Revolute)
        joint = KDL::Joint(l.coordinate_name, KDL::Vector::Zero(), kvec(l.axis), KDL::Joint::RotAxis);
    else if (l.type == JointType::Prismatic)
        joint = KDL::Joint(l.coordinate_name, KDL::Vector::Zero(), kvec(l.axis), KDL::Joint::TransAxis);
    const Eigen::Matrix3d& I = l.inertia;
    // RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz), about the cog; RigidBodyInertia(m, cog, Ic).
    const KDL::RotationalInertia Ic(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    KDL::Segment body(l.name, joint, kframe(l.post), KDL::RigidBodyInertia(l.mass, kvec(l.com), Ic));
    return {pre, body};
}

KDL::JntArray jnt(const Eigen::VectorXd& v) {
    KDL::JntArray a(static_cast<unsigned>(v.size()));
    a.data = v;
    return a;
}

void check(int status, const char* what) {
    if (status < 0) throw std::runtime_error(std::string("KDL ") + what + " failed with status " + std::to_string(status));
}

}  // namespace

KDL::Chain kdl_chain(const NumericModel& m) {
    if (!m.is_chain()) throw std::invalid_argument("model '" + m.name + "' is a tree, not a chain");
    KDL::Chain c;
    for (const auto& l : m.links) {
        auto [pre, body] = segments(l);
        c.addSegment(pre);
        c.addSegment(body);
    }
    return c;
}

std::unique_ptr<KDL::Tree> kdl_tree(const NumericModel& m) {
    auto t = std::make_unique<KDL::Tree>("base");
    for (const auto& l : m.links) {
        auto [pre, body] = segments(l);
        const std::string parent = l.parent < 0 ? std::string("base") : m.links[l.parent].name;
        if (!t->addSegment(pre, parent) || !t->addSegment(body, l.name + "_pre"))
            throw std::runtime_error("KDL tree: cannot add link '" + l.name + "'");
    }
    return t;
}

struct KdlOracle::Impl {
    KDL::Chain chain;
    std::unique_ptr<KDL::Tree> tree;  // never copied: that would renumber the joints
    std::unique_ptr<KDL::ChainIdSolver_RNE> chain_id, chain_id_nograv;
    std::unique_ptr<KDL::ChainDynParam> dyn;
    std::unique_ptr<KDL::TreeIdSolver_RNE> tree_id, tree_id_nograv;
    // TreeJntToJacSolver keeps a copy of the tree, numbered depth-first: `renumbered`
    // is such a copy, and q_index maps its joint numbers to the model's coordinates.
    std::unique_ptr<KDL::Tree> renumbered;
    std::unique_ptr<KDL::TreeJntToJacSolver> tree_jac;
    std::map<unsigned, int> q_index;
};

KdlOracle::KdlOracle(const NumericModel& m) : impl_(std::make_unique<Impl>()), dof_(m.dof()) {
    chain_mode_ = m.is_chain();
    for (const auto& l : m.links) link_names_.push_back(l.name);
    const KDL::Vector g = kvec(m.gravity);
    if (chain_mode_) {
        impl_->chain = kdl_chain(m);
        if (static_cast<int>(impl_->chain.getNrOfJoints()) != dof_) throw std::logic_error("KDL chain: joint count");
        impl_->chain_id = std::make_unique<KDL::ChainIdSolver_RNE>(impl_->chain, g);
        impl_->chain_id_nograv = std::make_unique<KDL::ChainIdSolver_RNE>(impl_->chain, KDL::Vector::Zero());
        impl_->dyn = std::make_unique<KDL::ChainDynParam>(impl_->chain, g);
    } else {
        impl_->tree = kdl_tree(m);
        if (static_cast<int>(impl_->tree->getNrOfJoints()) != dof_) throw std::logic_error("KDL tree: joint count");
        impl_->tree_id = std::make_unique<KDL::TreeIdSolver_RNE>(*impl_->tree, g);
        impl_->tree_id_nograv = std::make_unique<KDL::TreeIdSolver_RNE>(*impl_->tree, KDL::Vector::Zero());
        impl_->renumbered = std::make_unique<KDL::Tree>(*impl_->tree);
        impl_->tree_jac = std::make_unique<KDL::TreeJntToJacSolver>(*impl_->renumbered);
        for (const auto& [name, element] : impl_->renumbered->getSegments()) {
            const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
            if (j.getType() == KDL::Joint::Fixed) continue;
            for (int i = 0; i < dof_; ++i)
                if (m.coordinate_names[i] == j.getName()) impl_->q_index[GetTreeElementQNr(element)] = i;
        }
    }
    frames_ = m.frames;
}

KdlOracle::KdlOracle(const KDL::Chain& chain, const Eigen::Vector3d& gravity)
    : impl_(std::make_unique<Impl>()), dof_(static_cast<int>(chain.getNrOfJoints())) {
    const KDL::Vector g = kvec(gravity);
    impl_->chain = chain;
    impl_->chain_id = std::make_unique<KDL::ChainIdSolver_RNE>(impl_->chain, g);
    impl_->chain_id_nograv = std::make_unique<KDL::ChainIdSolver_RNE>(impl_->chain, KDL::Vector::Zero());
    impl_->dyn = std::make_unique<KDL::ChainDynParam>(impl_->chain, g);
}

KdlOracle::~KdlOracle() = default;

namespace {

Eigen::VectorXd run(KDL::ChainIdSolver_RNE& s, const KDL::Chain& c, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    KDL::JntArray tau(c.getNrOfJoints());
    const KDL::Wrenches f_ext(c.getNrOfSegments(), KDL::Wrench::Zero());
    check(s.CartToJnt(jnt(q), jnt(qd), jnt(qdd), f_ext, tau), "ChainIdSolver_RNE");
    return tau.data;
}

Eigen::VectorXd run(KDL::TreeIdSolver_RNE& s, const KDL::Tree& t, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    KDL::JntArray tau(t.getNrOfJoints());
    const KDL::WrenchMap f_ext;
    check(s.CartToJnt(jnt(q), jnt(qd), jnt(qdd), f_ext, tau), "TreeIdSolver_RNE");
    return tau.data;
}

}  // namespace

Eigen::VectorXd KdlOracle::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd) const {
    if (chain_mode_) return run(*impl_->chain_id, impl_->chain, q, qd, qdd);
    return run(*impl_->tree_id, *impl_->tree, q, qd, qdd);
}

Eigen::MatrixXd KdlOracle::mass_matrix(const Eigen::VectorXd& q) const {
    if (chain_mode_) {
        KDL::JntSpaceInertiaMatrix M(dof_);
        check(impl_->dyn->JntToMass(jnt(q), M), "ChainDynParam::JntToMass");
        return M.data;
    }
    Eigen::MatrixXd M(dof_, dof_);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof_);
    for (int i = 0; i < dof_; ++i)
        M.col(i) = run(*impl_->tree_id_nograv, *impl_->tree, q, zero, Eigen::VectorXd::Unit(dof_, i));
    return M;
}

Eigen::VectorXd KdlOracle::coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    if (chain_mode_) {
        KDL::JntArray h(dof_);
        check(impl_->dyn->JntToCoriolis(jnt(q), jnt(qd), h), "ChainDynParam::JntToCoriolis");
        return h.data;
    }
    return run(*impl_->tree_id_nograv, *impl_->tree, q, qd, Eigen::VectorXd::Zero(dof_));
}

Eigen::VectorXd KdlOracle::gravity(const Eigen::VectorXd& q) const {
    if (chain_mode_) {
        KDL::JntArray g(dof_);
        check(impl_->dyn->JntToGravity(jnt(q), g), "ChainDynParam::JntToGravity");
        return g.data;
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof_);
    return run(*impl_->tree_id, *impl_->tree, q, zero, zero);
}

std::vector<Eigen::Isometry3d> KdlOracle::link_frames(const Eigen::VectorXd& q) const {
    std::vector<KDL::Frame> frames(link_names_.size());
    if (chain_mode_) {
        KDL::ChainFkSolverPos_recursive fk(impl_->chain);
        for (size_t i = 0; i < link_names_.size(); ++i)
            check(fk.JntToCart(jnt(q), frames[i], static_cast<int>(2 * i + 2)), "ChainFkSolverPos_recursive");
    } else {
        // TreeFkSolverPos_recursive keeps a copy of the tree (renumbering its joints),
        // so compose the segments' own poses here, parents first.
        std::map<std::string, KDL::Frame> at{{"base", KDL::Frame::Identity()}};
        const KDL::Tree& t = *impl_->tree;
        for (size_t i = 0; i < link_names_.size(); ++i) {
            KDL::Frame f;
            for (const std::string& name : {link_names_[i] + "_pre", link_names_[i]}) {
                const auto el = t.getSegment(name);
                const KDL::Segment& seg = GetTreeElementSegment(el->second);
                const double qi = seg.getJoint().getType() == KDL::Joint::Fixed ? 0.0 : q[GetTreeElementQNr(el->second)];
                f = at.at(GetTreeElementParent(el->second)->first) * seg.pose(qi);
                at[name] = f;
            }
            frames[i] = f;
        }
    }
    std::vector<Eigen::Isometry3d> out;
    for (const KDL::Frame& f : frames) {
        Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r) {
            x.translation()[r] = f.p(r);
            for (int c = 0; c < 3; ++c) x.linear()(r, c) = f.M(r, c);
        }
        out.push_back(x);
    }
    return out;
}

namespace {

Eigen::Matrix3d rotation(const KDL::Rotation& R) {
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, c) = R(r, c);
    return out;
}

Eigen::Vector3d vector(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// The link a frame index is on, and the extra frame's placement (identity for a link).
std::pair<int, Eigen::Isometry3d> frame_on(const std::vector<std::string>& links, const std::vector<NumericFrame>& frames,
                                           int frame) {
    if (frame < static_cast<int>(links.size())) return {frame, Eigen::Isometry3d::Identity()};
    const NumericFrame& f = frames.at(static_cast<size_t>(frame) - links.size());
    return {f.parent, f.origin};
}

}  // namespace

Eigen::Matrix4d KdlOracle::frame_pose(const Eigen::VectorXd& q, int frame) const {
    const auto [link, origin] = frame_on(link_names_, frames_, frame);
    Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
    if (chain_mode_) {
        KDL::ChainFkSolverPos_recursive fk(impl_->chain);
        KDL::Frame f;
        check(fk.JntToCart(jnt(q), f, 2 * link + 2), "ChainFkSolverPos_recursive");
        x.linear() = rotation(f.M);
        x.translation() = vector(f.p);
    } else {
        x = link_frames(q)[static_cast<size_t>(link)];
    }
    return (x * origin).matrix();
}

Eigen::MatrixXd KdlOracle::frame_jacobian(const Eigen::VectorXd& q, int frame) const {
    const auto [link, origin] = frame_on(link_names_, frames_, frame);
    KDL::Jacobian J(static_cast<unsigned>(dof_));
    Eigen::MatrixXd out(6, dof_);
    if (chain_mode_) {
        KDL::ChainJntToJacSolver solver(impl_->chain);
        check(solver.JntToJac(jnt(q), J, 2 * link + 2), "ChainJntToJacSolver");
    } else {
        Eigen::VectorXd q_renumbered(dof_);
        for (const auto& [k, i] : impl_->q_index) q_renumbered[k] = q[i];
        KDL::Jacobian Jr(static_cast<unsigned>(dof_));
        check(impl_->tree_jac->JntToJac(jnt(q_renumbered), Jr, link_names_[static_cast<size_t>(link)]), "TreeJntToJacSolver");
        for (const auto& [k, i] : impl_->q_index) J.setColumn(static_cast<unsigned>(i), Jr.getColumn(k));
    }
    // The reference point from the link frame's origin to the frame's, base axes.
    const Eigen::Matrix3d R = frame_pose(q, link).topLeftCorner<3, 3>();
    J.changeRefPoint(kvec(R * origin.translation()));
    out = J.data;
    return out;
}

Eigen::VectorXd KdlOracle::frame_jacobian_dot_qd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int frame) const {
    const auto [link, origin] = frame_on(link_names_, frames_, frame);
    KDL::Twist t;
    if (chain_mode_) {
        KDL::ChainJntToJacDotSolver solver(impl_->chain);
        solver.setHybridRepresentation();
        check(solver.JntToJacDot(KDL::JntArrayVel(jnt(q), jnt(qd)), t, 2 * link + 2), "ChainJntToJacDotSolver");
    } else {
        KDL::Chain chain;
        if (!impl_->tree->getChain("base", link_names_[static_cast<size_t>(link)], chain))
            throw std::runtime_error("KDL Tree::getChain failed");
        std::vector<double> qc, qdc;
        for (const KDL::Segment& seg : chain.segments) {
            if (seg.getJoint().getType() == KDL::Joint::Fixed) continue;
            const unsigned i = GetTreeElementQNr(impl_->tree->getSegment(seg.getName())->second);  // model order
            qc.push_back(q[i]);
            qdc.push_back(qd[i]);
        }
        KDL::ChainJntToJacDotSolver solver(chain);
        solver.setHybridRepresentation();
        check(solver.JntToJacDot(KDL::JntArrayVel(jnt(Eigen::Map<Eigen::VectorXd>(qc.data(), static_cast<long>(qc.size()))),
                                                  jnt(Eigen::Map<Eigen::VectorXd>(qdc.data(), static_cast<long>(qdc.size())))),
                                 t, -1),
              "ChainJntToJacDotSolver");
    }
    Eigen::VectorXd out(6);
    out << vector(t.vel), vector(t.rot);
    // An extra frame at d from the link origin: a_f = a + α × d + ω × (ω × d).
    const Eigen::Vector3d d = frame_pose(q, link).topLeftCorner<3, 3>() * origin.translation();
    const Eigen::Vector3d w = frame_jacobian(q, link).bottomRows<3>() * qd;
    out.head<3>() += out.tail<3>().cross(d) + w.cross(w.cross(d));
    return out;
}

Eigen::VectorXd KdlOracle::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd, const Eigen::MatrixXd& wrenches) const {
    KDL::JntArray tau(static_cast<unsigned>(dof_));
    // The wrench in the segment's (the link's) frame, about its origin.
    auto local = [&](size_t link) {
        const Eigen::Matrix3d Rt = frame_pose(q, static_cast<int>(link)).topLeftCorner<3, 3>().transpose();
        const Eigen::Vector3d F = Rt * wrenches.col(static_cast<long>(link)).head<3>();
        const Eigen::Vector3d N = Rt * wrenches.col(static_cast<long>(link)).tail<3>();
        return KDL::Wrench(kvec(F), kvec(N));
    };
    if (chain_mode_) {
        KDL::Wrenches f(impl_->chain.getNrOfSegments(), KDL::Wrench::Zero());
        for (size_t l = 0; l < link_names_.size(); ++l) f[2 * l + 1] = local(l);
        check(impl_->chain_id->CartToJnt(jnt(q), jnt(qd), jnt(qdd), f, tau), "ChainIdSolver_RNE");
    } else {
        KDL::WrenchMap f;
        for (size_t l = 0; l < link_names_.size(); ++l) f[link_names_[l]] = local(l);
        check(impl_->tree_id->CartToJnt(jnt(q), jnt(qd), jnt(qdd), f, tau), "TreeIdSolver_RNE");
    }
    return tau.data;
}

Eigen::VectorXd kdl_inverse_dynamics(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) {
    return KdlOracle(m).inverse_dynamics(q, qd, qdd);
}

Eigen::MatrixXd kdl_mass_matrix(const NumericModel& m, const Eigen::VectorXd& q) {
    return KdlOracle(m).mass_matrix(q);
}

Eigen::VectorXd kdl_coriolis(const NumericModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    return KdlOracle(m).coriolis(q, qd);
}

Eigen::VectorXd kdl_gravity(const NumericModel& m, const Eigen::VectorXd& q) {
    return KdlOracle(m).gravity(q);
}

}  // namespace eomgen::test
