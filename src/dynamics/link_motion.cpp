// The outward pass of the symbolic Newton–Euler recursion (link_motion.hpp; the
// equations are in newton_euler.cpp's header comment).
#include "dynamics/link_motion.hpp"

#include "model/geometry.hpp"
#include "simplification/expansion_budget.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

long cost(const ex& e) {
    const OperationCount c = count_operations(e);
    return c.multiplications + c.additions + c.divisions + 10 * c.calls;
}

bool has_negative_coefficient(const ex& e) {
    if (!GiNaC::is_a<GiNaC::mul>(e)) return false;
    const ex c = e.op(e.nops() - 1);  // a mul's numeric coefficient comes last
    return GiNaC::is_a<GiNaC::numeric>(c) && GiNaC::ex_to<GiNaC::numeric>(c).is_negative();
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
    if (has_negative_coefficient(best) && !is_trivial(best)) return -(*this)(-best);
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

Spin::Spin(const Vec3& w, const Vec3& wd, const Keep& keep) {
    Mat3 products = mat3_zero();
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) products[a][b] = products[b][a] = keep(w[a] * w[b]);
    *this = Spin(products, wd);
}

Spin::Spin(const Mat3& products, const Vec3& wd) : P(products) {
    U = Mat3{{{-(P[1][1] + P[2][2]), P[0][1] - wd[2], P[0][2] + wd[1]},
              {P[0][1] + wd[2], -(P[0][0] + P[2][2]), P[1][2] - wd[0]},
              {P[0][2] - wd[1], P[1][2] + wd[0], -(P[0][0] + P[1][1])}}};
}

Vec3 Spin::times(const Vec3& v, const Keep& keep) const {
    if (is_zero(v)) return {0, 0, 0};
    Vec3 out;
    for (int a = 0; a < 3; ++a) {
        ex e = 0;
        for (int b = 0; b < 3; ++b)
            if (!v[b].is_zero()) e += keep(U[a][b]) * v[b];
        out[a] = keep(e);
    }
    return out;
}

OutwardMotion outward_pass(const Model& model, const RecursionState& st, const Keep& keep,
                        const std::function<void(size_t, const OutwardMotion&)>& per_link) {
    const size_t nl = model.links.size();
    auto outward = [&](size_t i) { return "link '" + model.links[i].name + "': velocities and accelerations"; };
    auto label = [](const std::string& quantity, size_t i) { return quantity + std::to_string(i + 1); };
    const Vec3 zero{0, 0, 0};
    keep.section("the base: gravity as its acceleration");
    const Vec3 a_base = st.gravity ? keep(scale(-1, model.gravity)) : zero;
    OutwardMotion m;
    m.frames.reserve(nl);  // each made in its link's step, so that its temporaries are in its section
    m.w.resize(nl);
    m.wd.resize(nl);
    m.a.resize(nl);
    m.spin.resize(nl);
    const Spin base_spin;
    for (size_t i = 0; i < nl; ++i) {
        const Link& link = model.links[i];
        keep.section(outward(i));
        const JointFrames& fr = m.frames.emplace_back(link, keep);
        const int p = link.parent;
        const Vec3& wp = p >= 0 ? m.w[p] : zero;
        const Vec3& wdp = p >= 0 ? m.wd[p] : zero;
        const Vec3& ap = p >= 0 ? m.a[p] : a_base;
        const Spin& sp = p >= 0 ? m.spin[p] : base_spin;
        const JointDrive drive = model.drive(static_cast<int>(i));
        const int qi = drive.index;
        const ex qd = qi >= 0 ? drive.scale * st.qd[qi] : ex(0), qdd = qi >= 0 ? drive.scale * st.qdd[qi] : ex(0);

        const Vec3 aJ = keep(add(ap, sp.times(fr.s, keep)));
        const Vec3 wp_i = fr.to_child(wp, keep);
        const Vec3 wdp_i = fr.to_child(wdp, keep);
        Vec3 aM = fr.to_child(aJ, keep);
        if (link.joint.type == JointType::Revolute) {
            m.w[i] = keep(add(wp_i, scale(qd, fr.z)));
            m.wd[i] = keep(add(add(wdp_i, cross(wp_i, scale(qd, fr.z))), scale(qdd, fr.z)));
            m.spin[i] = Spin(m.w[i], m.wd[i], keep);
        } else {
            m.w[i] = wp_i;
            m.wd[i] = wdp_i;
            m.spin[i] = Spin(m.w[i], m.wd[i], keep);
            if (link.joint.type == JointType::Prismatic) {
                const ex q = link.joint.position();
                aM = keep(add(add(aM, m.spin[i].times(scale(q, fr.z), keep)),
                              add(scale(2, cross(m.w[i], scale(qd, fr.z))), scale(qdd, fr.z))));
            }
        }
        m.a[i] = keep(add(aM, m.spin[i].times(fr.r, keep)));
        keep.name(m.w[i], label("w", i));
        keep.name(m.wd[i], label("wd", i));
        keep.name(m.a[i], label("a", i));
        per_link(i, m);
    }
    return m;
}

}  // namespace eomgen
