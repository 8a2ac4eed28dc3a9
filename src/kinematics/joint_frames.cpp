// How the recursions keep intermediates, and the factors between a link and its
// parent (joint_frames.hpp).
#include "kinematics/joint_frames.hpp"

#include "simplification/canonical_order.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

long cost(const ex& e) {
    const OperationCount c = count_operations(e);
    return c.multiplications + c.additions + c.divisions + 10 * c.calls;
}

// Whether e is negative in its structural sign (canonical_order.hpp), which does not
// depend on GiNaC's order: a product with a sum in it, a (lc - a), is kept with the
// sum's sign-normal form whichever sign GiNaC gave the sum in this run (GiNaC makes a
// sum inside a product start with a positive term in its hash order, which varies
// from run to run with the libraries' addresses).
bool is_negative(const ex& e) {
    if (!GiNaC::is_a<GiNaC::mul>(e)) return false;
    CanonicalOrder order;
    return order.sign(e) < 0;
}

bool is_trivial(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::constant>(e))
        return true;
    return GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2 && e.op(1).is_equal(-1) && GiNaC::is_a<GiNaC::symbol>(e.op(0));
}

Vec3 apply(const Mat3& R, const Vec3& v, const Keep& keep) { return is_identity(R) ? v : keep(mul(R, v)); }

}  // namespace

ex Keep::operator()(const ex& e) const {
    if (!builder_ || is_trivial(e)) return e;
    ex best = e;
    if (!GiNaC::is_a<GiNaC::function>(e)) {
        const ex x = bounded_expand(e, "the links' motion");
        if (cost(x) < cost(e)) best = x;
    }
    if (is_negative(best) && !is_trivial(best)) return -(*this)(-best);
    return builder_->define(best);
}

void Keep::name(const Vec3& v, const std::string& name) const {
    if (!builder_) return;
    static const char* const axis[] = {"_x", "_y", "_z"};
    for (int a = 0; a < 3; ++a) builder_->name(v[a], name + axis[a]);
}

JointFrames::JointFrames(const Link& link, const Keep& keep) {
    pre_R = keep(link.pre.R);
    post_R = keep(link.post.R);
    joint_R = mat3_identity();
    slide = {0, 0, 0};
    if (link.joint.type == JointType::Revolute) {
        const ex q = link.joint.position(), angle = trig_angle(q);
        const ex c = keep(GiNaC::cos(angle)), sn = keep(GiNaC::sin(angle));
        GiNaC::exmap trig{{GiNaC::cos(angle), c}, {GiNaC::sin(angle), sn}};
        joint_R = keep(subs(rot_axis(link.joint.axis, q), trig));
    } else if (link.joint.type == JointType::Prismatic) {
        slide = scale(link.joint.position(), link.joint.axis);
    }
    pre_Rt = transpose(pre_R);
    post_Rt = transpose(post_R);
    joint_Rt = transpose(joint_R);
    z = keep(mul(post_Rt, link.joint.axis));
    r = keep(mul(post_Rt, link.post.p));
    s = keep(link.pre.p);
}

Vec3 JointFrames::to_child(const Vec3& v, const Keep& keep) const {
    return apply(post_Rt, apply(joint_Rt, apply(pre_Rt, v, keep), keep), keep);
}
Vec3 JointFrames::to_parent(const Vec3& v, const Keep& keep) const {
    return apply(pre_R, apply(joint_R, apply(post_R, v, keep), keep), keep);
}
Vec3 JointFrames::arm(const Keep& keep) const { return is_zero(slide) ? s : keep(add(s, mul(pre_R, slide))); }

}  // namespace eomgen
