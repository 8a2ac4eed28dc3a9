#include "model/joint_locks.hpp"

#include <map>
#include <set>

#include "model/expression.hpp"
#include "model/geometry.hpp"
#include "simplification/inexact_numbers.hpp"

namespace eomgen {

// (cos(3/10) is no entry to carry: floating point)
Transform joint_motion(const Joint& j, const GiNaC::ex& value) {
    if (j.type == JointType::Prismatic) return translation(scale(value, j.axis));
    Mat3 R = rot_axis(j.axis, value);
    for (auto& row : R)
        for (auto& e : row) {
            e = e.expand();
            if (!GiNaC::is_a<GiNaC::numeric>(e)) e = to_working_precision(GiNaC::evalf(e));
        }
    return rotation(R);
}

std::string locked_joint_name(const std::string& lock) { return lock.substr(0, lock.find('=')); }

void lock_joints(Model& model, const ModelOptions& options) {
    if (options.locks.empty() && options.locked_subtrees.empty()) return;
    const SourceLocation file{model.source, 0, 0};
    auto named = [](const std::string& name, const std::string& source, const std::string& wanted) {
        return name == wanted || (!source.empty() && source == wanted);
    };
    std::map<size_t, GiNaC::ex> locked;  // link -> value
    std::set<size_t> named_locks;        // the links --lock names
    for (const std::string& lock : options.locks) {
        const size_t eq = lock.find('=');
        const std::string joint = locked_joint_name(lock);
        GiNaC::ex value = 0;
        if (eq != std::string::npos) {
            value = parse_expression(lock.substr(eq + 1), {}, file);
            if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(value)))
                throw ModelError(file, "--lock " + lock + ": the value is not a number");
        }
        bool found = false;
        for (size_t i = 0; i < model.links.size(); ++i) {
            const Joint& j = model.links[i].joint;
            if (j.type == JointType::Fixed || !named(j.name, j.source_name, joint)) continue;
            locked[i] = value;
            named_locks.insert(i);
            found = true;
        }
        if (!found) throw ModelError(file, "--lock " + lock + ": the model has no moving joint '" + joint + "'");
    }
    for (const std::string& subtree : options.locked_subtrees) {
        size_t top = model.links.size();
        for (size_t i = 0; i < model.links.size() && top == model.links.size(); ++i)
            if (named(model.links[i].name, model.links[i].source_name, subtree)) top = i;
        if (top == model.links.size())
            throw ModelError(file, "--lock-subtree " + subtree + ": the model has no link '" + subtree + "'");
        // Parents come before their children in the model's links.
        std::vector<bool> below(model.links.size(), false);
        for (size_t i = top; i < model.links.size(); ++i) {
            const int parent = model.links[i].parent;
            below[i] = i == top || (parent >= 0 && below[static_cast<size_t>(parent)]);
            if (below[i] && model.links[i].joint.type != JointType::Fixed) locked.emplace(i, 0);
        }
    }
    // Coupled joints (model/joint_coupling.hpp; their offset is in `pre` already): one
    // that follows a locked leader is fixed where the coupling puts it, unless --lock
    // names it; a locked one stops following.
    std::map<size_t, GiNaC::ex> motion;  // link -> the displacement still to fold in
    for (const auto& [i, value] : locked) {
        const auto& c = model.links[i].joint.mimic;
        if (!c) {
            motion[i] = value;
            continue;
        }
        const auto lead = locked.find(static_cast<size_t>(c->leader_link));
        motion[i] = lead != locked.end() && !named_locks.count(i) ? c->multiplier * lead->second : value - c->offset;
    }
    for (size_t i = 0; i < model.links.size(); ++i) {
        const auto& c = model.links[i].joint.mimic;
        if (!c || locked.count(i)) continue;
        const auto lead = locked.find(static_cast<size_t>(c->leader_link));
        if (lead != locked.end()) motion[i] = c->multiplier * lead->second;
    }
    GiNaC::exmap at_value;
    for (const auto& [i, value] : motion) {
        Link& link = model.links[i];
        Joint& j = link.joint;
        at_value[j.q] = value;
        at_value[j.qd] = 0;
        at_value[j.qdd] = 0;
        link.pre = compose(link.pre, joint_motion(j, value));
        link.placement = PlacementKind::Origin;
        j.type = JointType::Fixed;
        j.spring_stiffness.reset();
        j.damping.reset();
        j.rotor.reset();
        j.friction.reset();
        j.mimic.reset();
    }
    for (Load& l : model.loads) {
        l.force = subs(l.force, at_value);
        l.point = subs(l.point, at_value);
        l.torque = subs(l.torque, at_value);
    }
    model.index_coordinates();
    if (model.coordinate_links.empty()) throw ModelError(file, "every moving joint is locked: nothing is left to derive");
}

}  // namespace eomgen
