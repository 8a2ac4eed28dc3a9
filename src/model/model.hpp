// The mechanism description: parsed, validated and immutable once built.
//
// A model is a tree of rigid links (docs/model-file.md). Each link hangs from its parent
// through a constant placement and one joint:
//   X_link = X_parent · pre · Joint(q) · post
// where Joint(q) rotates by q about `axis` (revolute) or translates by q along it
// (prismatic). `origin` gives pre = Origin, post = I; standard and modified
// Denavit–Hartenberg tables are reduced to the same (pre, axis = z, post) form, so
// the kinematics never needs to know which convention the file used.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eomgen {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<std::array<GiNaC::ex, 3>, 3>;

/// Where a piece of input came from, for `FILE:LINE:COL: error: ...` messages.
struct SourceLocation {
    std::string file;
    int line = 0;    // 1-based; 0 when unknown
    int column = 0;  // 1-based; 0 when unknown
};

/// Bad input: the message is printed as `FILE:LINE:COL: error: MESSAGE` and the
/// program exits with status 2 without writing any output.
class ModelError : public std::runtime_error {
public:
    ModelError(SourceLocation where, const std::string& message);
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

/// Input that is accepted but probably not what was meant. The model is used as
/// it is; the commands print `FILE:LINE:COL: warning: MESSAGE` on stderr (library
/// code does not print).
struct ModelWarning {
    SourceLocation where;
    std::string message;
    /// `FILE:LINE:COL: warning: MESSAGE` (`FILE: warning: ...` when the line is unknown).
    std::string text() const;
};

/// `FILE:LINE:COL: KIND: MESSAGE`, the form of every error and warning about input.
std::string located_message(const SourceLocation& where, const std::string& kind, const std::string& message);

/// How a model file is read; the same for YAML and URDF.
struct ModelOptions {
    /// An inertia tensor that is not positive semi-definite or breaks the triangle
    /// inequality (at the parameters' defaults) is a warning, not an error. A YAML
    /// model asks for the same with the top-level key `allow_inconsistent_inertia: true`.
    bool allow_inconsistent_inertia = false;
    /// URDF: a tensor that breaks the triangle inequality is an error, as in a YAML
    /// model (by default a published description's is a warning).
    bool strict_inertia = false;
    /// Joints made fixed (model/joint_locks.hpp): "JOINT" (at 0) or "JOINT=VALUE",
    /// by the model's or the URDF's name.
    std::vector<std::string> locks;
    /// Links whose own joint and every joint below them are made fixed at 0.
    std::vector<std::string> locked_subtrees;
};

struct Parameter {
    std::string name;
    GiNaC::symbol symbol;
    std::optional<double> value;  // default value, if the file gives one
    GiNaC::ex exact_value;        // the default as an exact GiNaC number (rational where typed so)
    std::string latex;            // TeX name ("" = derive one from the name)
    std::string doc;
    SourceLocation doc_where;     // where the model file gives `doc` (for errors about its text)
};

enum class JointType { Revolute, Prismatic, Fixed };

/// A rigid transform (rotation R, translation p): x_parent = R x_child + p.
struct Transform {
    Mat3 R;
    Vec3 p;
    static Transform identity();
};

/// The actuator's rotor behind a gear of ratio r (joint speed = rotor speed / r):
/// its reflected inertia r² J_m is added to M_ii. The gyroscopic coupling of a
/// spinning rotor with the links' motion is neglected: the simple model of the
/// actuator dynamics in Spong, Hutchinson & Vidyasagar, "Robot Modeling and
/// Control" (Wiley, 2006), where J_m r² is added to the link inertia seen by joint i.
struct Rotor {
    GiNaC::ex inertia;     // J_m, about the rotor's axis
    GiNaC::ex gear_ratio;  // r (non-zero)
};

enum class CoulombModel { Smooth, Sign };

/// Joint friction in D: b q̇ + f_c tanh(q̇/ε) (smooth) or b q̇ + f_c sign(q̇) (sign).
struct Friction {
    GiNaC::ex viscous = 0;   // b
    GiNaC::ex coulomb = 0;   // f_c
    CoulombModel model = CoulombModel::Smooth;
    GiNaC::ex smoothing = GiNaC::numeric(1, 1000);  // ε of the smooth model
};

/// A coupled joint (a URDF `<mimic>`, the model file's `mimic:`): it moves as
/// multiplier · q_leader + offset and has no coordinate of its own. Its motion enters
/// the kinematics through the leader's coordinate, so every equation is the reduced
/// one (M_r = Sᵀ M S with S = ∂q_all/∂q, the follower's torque carried to its leader
/// as multiplier · τ). model/joint_coupling.hpp resolves it.
struct Coupling {
    std::string leader;        // the leading joint, by the model's or the file's name
    GiNaC::ex multiplier = 1;  // an exact number, not zero
    GiNaC::ex offset = 0;      // an exact number; folded into the link's `pre` once resolved
    SourceLocation where;
    // Resolved (a follower of a follower leads from the end of the chain):
    int leader_link = -1;      // the link whose joint is the leading coordinate
    GiNaC::symbol q, qd, qdd;  // the leader's symbols
};

struct Joint {
    std::string name;  // the generalized coordinate's name (empty for a fixed joint)
    std::string source_name;  // the name in the file where it differs from `name` (a URDF's)
    JointType type = JointType::Revolute;
    Vec3 axis;         // unit vector in the joint frame (exact where possible)
    // Generalized coordinate, velocity and acceleration symbols (name, name_dot, name_ddot).
    GiNaC::symbol q, qd, qdd;
    std::optional<GiNaC::ex> spring_stiffness;  // adds 1/2 k (q - rest)^2 to V
    GiNaC::ex spring_rest = 0;
    std::optional<GiNaC::ex> damping;  // viscous: generalized force -b qdot
    std::optional<Rotor> rotor;        // reflected rotor inertia (equations.hpp: reflected_inertia)
    std::optional<Friction> friction;  // viscous and Coulomb friction (equations.hpp: joint_friction)
    bool actuated = true;  // `actuated: false`: a passive joint (no torque in `simulate`)
    std::optional<Coupling> mimic;  // a coupled joint (no coordinate of its own)

    /// The joint's displacement (angle or slide) and its rates: q, q̇, q̈, or for a
    /// resolved coupled joint multiplier times the leader's (its offset is in `pre`).
    GiNaC::ex position() const { return mimic ? mimic->multiplier * mimic->q : GiNaC::ex(q); }
    GiNaC::ex velocity() const { return mimic ? mimic->multiplier * mimic->qd : GiNaC::ex(qd); }
    GiNaC::ex acceleration() const { return mimic ? mimic->multiplier * mimic->qdd : GiNaC::ex(qdd); }
};

/// How a link's joint moves with q: its displacement is `scale` · q[index] (plus a
/// constant in its placement). index -1 for a fixed joint.
struct JointDrive {
    int index = -1;
    GiNaC::ex scale = 0;
};

enum class PlacementKind { Origin, DH, MDH };

struct Link {
    std::string name;
    std::string source_name;  // the name in the file where it differs from `name` (a URDF's)
    int parent = -1;  // index into Model::links, -1 for the base
    Joint joint;
    PlacementKind placement = PlacementKind::Origin;
    Transform pre;   // parent frame -> joint frame
    Transform post;  // moved joint frame -> link frame
    GiNaC::ex mass = 0;
    Vec3 com{0, 0, 0};  // centre of mass, link frame
    Mat3 inertia;       // about the centre of mass, link-frame axes
    bool has_inertia = false;
    SourceLocation where;
};

/// An external load (the model's `loads:`): a force through a point of a link and a
/// torque on it, constant in base axes or turning with the link (link axes). It
/// enters the equations as the generalized force Q = Jᵀ (force; torque).
struct Load {
    int link = -1;                // index into Model::links
    Vec3 force{0, 0, 0};
    Vec3 point{0, 0, 0};          // where the force acts, link frame
    Vec3 torque{0, 0, 0};
    bool link_axes = false;       // force and torque components in link axes (else base axes)
    SourceLocation where;
};

/// A named frame fixed to a link (the model file's `frames:`): X_frame = X_link · origin.
struct Frame {
    std::string name;
    int parent = -1;   // index into Model::links
    Transform origin;  // link frame -> this frame
    SourceLocation where;
};

struct Model {
    std::string name;
    std::string title;
    SourceLocation title_where;  // where the model file gives the title (for errors about its text)
    std::string source;  // the file it was read from ("<built-in>" for the default)
    std::vector<Parameter> parameters;
    std::vector<Link> links;
    /// Extra frames fixed to links (`frames:`), in file order.
    std::vector<Frame> frames;
    Vec3 gravity;
    std::vector<Load> loads;  // external forces and torques, file order
    /// Indices into `links` of the links whose joint is not fixed, in link order:
    /// the generalized coordinates q_0 ... q_{n-1}.
    std::vector<int> coordinate_links;
    /// What the parser or importer accepted but warns about, in file order.
    std::vector<ModelWarning> warnings;

    int dof() const { return static_cast<int>(coordinate_links.size()); }
    /// The names that differ from the file's (a URDF's `base` below the root, `a__b`,
    /// names that map alike): "link 'base' is base_, joint 'a__b' is a_b"; "" when none.
    std::string renamed_text() const;
    /// The coupled joints, each as its equation in the model's names:
    /// "finger_right = finger_left, j5 = -2*j4 + 3/10"; "" when none.
    std::string couplings_text() const;
    const Joint& coordinate(int i) const { return links[coordinate_links[i]].joint; }
    /// The coordinates' names, in the order of q.
    std::vector<std::string> coordinate_names() const;
    /// Index of link `l`'s coordinate in q, or -1 for a fixed or a coupled joint.
    int coordinate_index(int link) const;
    /// Which coordinate moves link `l`'s joint, and by how much: (its own, 1), (its
    /// leader's, the multiplier) for a coupled joint, (-1, 0) for a fixed one.
    JointDrive drive(int link) const;
    /// The links whose joint moves (fixed joints left out), from `link` towards the
    /// base, `link` itself first when its joint moves.
    std::vector<int> moving_joints_to_base(int link) const;
    /// Rebuilds `coordinate_links`: the links whose joint is neither fixed nor coupled.
    void index_coordinates();
    /// Whether any joint is coupled to another.
    bool has_couplings() const;
    const Parameter* find_parameter(const std::string& name) const;
    /// Substitutions parameter symbol -> default value (exact numbers), for every
    /// parameter that has one (or only those in `names`, when given).
    GiNaC::exmap default_values(const std::vector<std::string>* names = nullptr) const;
    /// All coordinate, velocity and acceleration symbols in coordinate order.
    std::vector<GiNaC::symbol> q() const;
    std::vector<GiNaC::symbol> qd() const;
    std::vector<GiNaC::symbol> qdd() const;
    /// Every symbol name a model expression may use: parameters, coordinates and
    /// their _dot/_ddot names.
    GiNaC::symtab symbols() const;
    /// Every expression of the model that the dynamics read (for_each_expression).
    std::vector<GiNaC::ex> expressions() const;
};

/// The parameter g = 9.81 (exactly 981/100) that a model without a gravity key (or a
/// URDF, which has none) gets; `doc` says why it was added.
Parameter standard_gravity_parameter(const std::string& doc);

/// Reads and validates a model file (YAML, docs/model-file.md). Throws ModelError.
Model load_model(const std::string& path, const ModelOptions& options = {});
/// The same from text; `filename` is used in messages only.
Model parse_model(const std::string& text, const std::string& filename, const ModelOptions& options = {});
/// Lecture 1's planar two-link arm with slender uniform links.
Model builtin_model();
/// The YAML text of the built-in model (shipped as models/two_link_planar.yaml too).
const std::string& builtin_model_yaml();

/// Calls `f` on every expression of `model` that the dynamics or the kinematics
/// read: gravity, the loads, per link its placements, mass, centre of mass,
/// inertia, joint axis, spring, damping, rotor and friction, then the extra frames'
/// placements. `M` is Model (f takes GiNaC::ex&, and may replace it) or const Model
/// (f takes const GiNaC::ex&). The one list of them, for what
/// walks them all (Model::expressions, model/bake.hpp substitute_into_model).
template <class M, class F>
void for_each_expression(M& model, F&& f) {
    for (auto& e : model.gravity) f(e);
    for (auto& load : model.loads)
        for (auto* v : {&load.force, &load.point, &load.torque})
            for (auto& e : *v) f(e);
    auto transform = [&](auto& t) {
        for (auto& row : t.R)
            for (auto& e : row) f(e);
        for (auto& e : t.p) f(e);
    };
    for (auto& l : model.links) {
        transform(l.pre);
        transform(l.post);
        f(l.mass);
        for (auto& e : l.com) f(e);
        for (auto& row : l.inertia)
            for (auto& e : row) f(e);
        auto& j = l.joint;
        for (auto& e : j.axis) f(e);
        if (j.spring_stiffness) f(*j.spring_stiffness);
        f(j.spring_rest);
        if (j.damping) f(*j.damping);
        if (j.rotor) {
            f(j.rotor->inertia);
            f(j.rotor->gear_ratio);
        }
        if (j.friction) {
            f(j.friction->viscous);
            f(j.friction->coulomb);
            f(j.friction->smoothing);
        }
    }
    for (auto& fr : model.frames) transform(fr.origin);
}

}  // namespace eomgen
