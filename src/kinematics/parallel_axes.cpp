#include "kinematics/parallel_axes.hpp"

#include <cmath>

#include "model/geometry.hpp"
#include "simplification/trig_canonical.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// Whether x is zero for every value of the parameters: exactly, or, for a number
// that comes from typed decimals (pi/2 as 1.5707963268), up to that rounding.
bool vanishes(const ex& x) {
    const ex e = bounded_expand(x, "the kinematics");
    if (GiNaC::is_a<GiNaC::numeric>(e)) return std::abs(GiNaC::ex_to<GiNaC::numeric>(e).to_double()) < 1e-9;
    try {
        return trig_is_zero(e);
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

int ParallelAxes::groups() const {
    int n = 0;
    for (size_t i = 0; i < revolute.size(); ++i)
        if (revolute[i] && parallel_parent[i] < 0) ++n;
    return n;
}

ParallelAxes parallel_axes(const Model& model) {
    const int n = model.dof();
    ParallelAxes out;
    out.parallel_parent.assign(n, -1);
    out.revolute.assign(n, false);
    for (int i = 0; i < n; ++i) {
        const int link = model.coordinate_links[i];
        const Link& l = model.links[link];
        if (l.joint.type != JointType::Revolute) continue;
        out.revolute[i] = true;
        // The rotation from the nearest revolute ancestor's moved joint frame to this
        // joint's frame: that ancestor's rotation turns about its own axis and leaves
        // the axis where it is, so only the constant rotations in between matter.
        Mat3 R = l.pre.R;
        int a = l.parent;
        while (a >= 0 && model.links[a].joint.type != JointType::Revolute) {
            R = mul(mul(model.links[a].pre.R, model.links[a].post.R), R);
            a = model.links[a].parent;
        }
        if (a < 0) continue;
        R = mul(model.links[a].post.R, R);
        const Vec3 c = cross(model.links[a].joint.axis, mul(R, l.joint.axis));
        if (vanishes(c[0]) && vanishes(c[1]) && vanishes(c[2])) out.parallel_parent[i] = model.coordinate_index(a);
    }
    return out;
}

}  // namespace eomgen
