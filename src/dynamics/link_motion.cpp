// The outward pass of the symbolic Newton–Euler recursion (link_motion.hpp; the
// equations are in newton_euler.cpp's header comment).
#include "dynamics/link_motion.hpp"

#include "model/geometry.hpp"

namespace eomgen {

using GiNaC::ex;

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
