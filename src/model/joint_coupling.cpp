#include "model/joint_coupling.hpp"

#include <map>

#include "model/geometry.hpp"
#include "model/joint_locks.hpp"

namespace eomgen {

namespace {

bool named(const Joint& j, const std::string& wanted) {
    return j.name == wanted || (!j.source_name.empty() && j.source_name == wanted);
}

std::string shown(const Joint& j) { return j.source_name.empty() ? j.name : j.source_name; }

}  // namespace

void resolve_couplings(Model& model) {
    if (!model.has_couplings()) return;
    const size_t n = model.links.size();
    // The file's direct leader of each follower, by link.
    std::vector<int> leader(n, -1);
    for (size_t i = 0; i < n; ++i) {
        Joint& j = model.links[i].joint;
        if (!j.mimic) continue;
        const Coupling& c = *j.mimic;
        if (j.type == JointType::Fixed) {  // (the importers drop a fixed joint's mimic)
            j.mimic.reset();
            continue;
        }
        const GiNaC::ex m = GiNaC::evalf(c.multiplier), o = GiNaC::evalf(c.offset);
        if (!GiNaC::is_a<GiNaC::numeric>(m) || !GiNaC::is_a<GiNaC::numeric>(o))
            throw ModelError(c.where, "joint '" + shown(j) + "': the mimic's multiplier and offset must be numbers");
        if (c.multiplier.is_zero())
            throw ModelError(c.where, "joint '" + shown(j) + "' mimics '" + c.leader +
                                          "' with multiplier 0: a joint that does not move is a fixed joint");
        const char* own = j.spring_stiffness ? "a spring" : j.damping ? "damping" : j.rotor ? "a rotor" : j.friction ? "friction" : nullptr;
        if (own)
            throw ModelError(c.where, "joint '" + shown(j) + "' follows '" + c.leader + "' (mimic) and has " + own +
                                          ": give it to the leading joint (a coupled joint has no coordinate of its own)");
        for (size_t k = 0; k < n && leader[i] < 0; ++k)
            if (k != i && model.links[k].joint.type != JointType::Fixed && named(model.links[k].joint, c.leader))
                leader[i] = static_cast<int>(k);
        if (leader[i] < 0) {
            const bool self = named(j, c.leader);
            throw ModelError(c.where, "joint '" + shown(j) + "' mimics '" + c.leader + "', " +
                                          (self ? "itself" : "which is no moving joint of the model"));
        }
    }
    // Compose along chains of followers: q_i = m_i (m_k q + o_k) + o_i.
    struct Resolved {
        int link;
        GiNaC::ex multiplier, offset;
    };
    std::map<int, Resolved> resolved;
    for (size_t i = 0; i < n; ++i) {
        if (!model.links[i].joint.mimic) continue;
        GiNaC::ex m = 1, o = 0;
        int at = static_cast<int>(i);
        for (size_t steps = 0; model.links[static_cast<size_t>(at)].joint.mimic; ++steps) {
            const Coupling& c = *model.links[static_cast<size_t>(at)].joint.mimic;
            if (steps > n)
                throw ModelError(model.links[i].joint.mimic->where, "joint '" + shown(model.links[i].joint) +
                                              "': its mimic joints lead back to it (a cycle): one of them must move on its own");
            o = o + m * c.offset;
            m = m * c.multiplier;
            at = leader[static_cast<size_t>(at)];
        }
        resolved[static_cast<int>(i)] = {at, m, o};
    }
    GiNaC::exmap follower_symbols;
    for (const auto& [i, r] : resolved) {
        Link& link = model.links[static_cast<size_t>(i)];
        Joint& j = link.joint;
        const Joint& lead = model.links[static_cast<size_t>(r.link)].joint;
        Coupling& c = *j.mimic;
        c.leader = lead.name;
        c.leader_link = r.link;
        c.multiplier = r.multiplier;
        c.offset = r.offset;
        c.q = lead.q;
        c.qd = lead.qd;
        c.qdd = lead.qdd;
        if (!r.offset.is_zero()) {
            link.pre = compose(link.pre, joint_motion(j, r.offset));
            link.placement = PlacementKind::Origin;
        }
        follower_symbols[j.q] = r.multiplier * lead.q + r.offset;
        follower_symbols[j.qd] = r.multiplier * lead.qd;
        follower_symbols[j.qdd] = r.multiplier * lead.qdd;
    }
    for (Load& l : model.loads) {
        l.force = subs(l.force, follower_symbols);
        l.point = subs(l.point, follower_symbols);
        l.torque = subs(l.torque, follower_symbols);
    }
    model.index_coordinates();
}

}  // namespace eomgen
