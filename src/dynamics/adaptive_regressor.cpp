// The adaptive-control form of the regressor: the linear Newton–Euler recursion with
// two velocities and every velocity product polarized (adaptive_regressor.hpp).
#include "dynamics/adaptive_regressor.hpp"

#include <stdexcept>
#include <string>

#include "dynamics/link_motion.hpp"
#include "model/geometry.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// The reference velocities enter only through the polarized products ½(x y_r + x_r y),
// so the recursion carries the halves x_h = x_r / 2 (from q̇_r / 2) and writes
// x y_h + x_h y: no factor ½ at every product.

// x × y_h + x_h × y = ½(x × y_r + x_r × y), the polarization of x × y.
Vec3 polarized_cross(const Vec3& x, const Vec3& x_h, const Vec3& y, const Vec3& y_h) {
    return add(cross(x, y_h), cross(x_h, y));
}

// U = [ω̇×] + [ω×]² with the products ω_a ω_b polarized: ω_a ω_h,b + ω_h,a ω_b.
Spin polarized_spin(const Vec3& w, const Vec3& w_h, const Vec3& wd, const Keep& keep) {
    Mat3 P = mat3_zero();
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) P[a][b] = P[b][a] = keep(w[a] * w_h[b] + w_h[a] * w[b]);
    return Spin(P, wd);
}

// Per link (model order, link frame): ω from q̇, ω_h = ω_r / 2 from q̇_r / 2, and the
// polarized angular acceleration, origin acceleration (gravity as the base's −g) and spin.
struct TwoVelocityMotion {
    std::vector<JointFrames> frames;
    std::vector<Vec3> w, w_h, wd, a;
    std::vector<Spin> spin;
};

TwoVelocityMotion outward(const Model& model, const ExVector& qd, const ExVector& qd_h, const ExVector& qdd_r,
                          const Keep& keep) {
    auto label = [](const std::string& quantity, size_t i) { return quantity + std::to_string(i + 1); };
    const size_t nl = model.links.size();
    const Vec3 zero{0, 0, 0};
    const Vec3 a_base = scale(-1, model.gravity);
    const Spin at_rest;
    TwoVelocityMotion m;
    m.frames.reserve(nl);
    m.w.resize(nl);
    m.w_h.resize(nl);
    m.wd.resize(nl);
    m.a.resize(nl);
    m.spin.resize(nl);
    for (size_t i = 0; i < nl; ++i) {
        const Link& link = model.links[i];
        keep.section("link '" + link.name + "': velocities (both) and accelerations");
        const JointFrames& fr = m.frames.emplace_back(link, keep);
        const int p = link.parent;
        const JointDrive drive = model.drive(static_cast<int>(i));
        const int qi = drive.index;
        const Vec3 w_p = fr.to_child(p >= 0 ? m.w[p] : zero, keep);
        const Vec3 w_hp = fr.to_child(p >= 0 ? m.w_h[p] : zero, keep);
        const Vec3 wd_p = fr.to_child(p >= 0 ? m.wd[p] : zero, keep);
        const Vec3 a_joint = keep(add(p >= 0 ? m.a[p] : a_base, (p >= 0 ? m.spin[p] : at_rest).times(fr.s, keep)));
        Vec3 a_origin = fr.to_child(a_joint, keep);
        m.w[i] = w_p;
        m.w_h[i] = w_hp;
        m.wd[i] = wd_p;
        Vec3 dz{0, 0, 0}, dz_h{0, 0, 0}, ddz{0, 0, 0};  // q̇ z, q̇_r z / 2, q̈_r z
        if (qi >= 0) {
            dz = scale(drive.scale * qd[qi], fr.z);
            dz_h = scale(drive.scale * qd_h[qi], fr.z);
            ddz = scale(drive.scale * qdd_r[qi], fr.z);
        }
        if (link.joint.type == JointType::Revolute) {
            m.w[i] = keep(add(w_p, dz));
            m.w_h[i] = keep(add(w_hp, dz_h));
            m.wd[i] = keep(add(add(wd_p, polarized_cross(w_p, w_hp, dz, dz_h)), ddz));
        }
        m.spin[i] = polarized_spin(m.w[i], m.w_h[i], m.wd[i], keep);
        if (link.joint.type == JointType::Prismatic) {
            // U (q z) + 2 ω × q̇ z + q̈ z, polarized: 2 (ω × q̇_h z + ω_h × q̇ z).
            const Vec3 coriolis = scale(2, polarized_cross(m.w[i], m.w_h[i], dz, dz_h));
            a_origin = keep(add(add(a_origin, m.spin[i].times(scale(link.joint.position(), fr.z), keep)), add(coriolis, ddz)));
        }
        m.a[i] = keep(add(a_origin, m.spin[i].times(fr.r, keep)));
        keep.name(m.w[i], label("w", i));
        keep.name(m.w_h[i], label("w_h", i));
        keep.name(m.wd[i], label("wd", i));
        keep.name(m.a[i], label("a", i));
    }
    return m;
}

// `wanted`, with underscores appended until no symbol of the model has that name.
std::string free_name(const GiNaC::symtab& taken, std::string wanted) {
    while (taken.count(wanted)) wanted += "_";
    return wanted;
}

// The adaptive form, its intermediate quantities kept by `keep`.
AdaptiveRegressor adaptive_with(const Model& model, const Regressor& r, RegressorForm form,
                                const AdaptiveRegressor* symbols_of, const Keep& keep) {
    const int n = model.dof();
    const GiNaC::symtab taken = model.symbols();
    AdaptiveRegressor out;
    if (symbols_of) {
        out.qd_r = symbols_of->qd_r;
        out.qdd_r = symbols_of->qdd_r;
    } else {
        for (int i = 0; i < n; ++i) {
            const std::string& name = model.coordinate(i).name;
            out.qd_r.emplace_back(free_name(taken, name + "_dot_r"));
            out.qdd_r.emplace_back(free_name(taken, name + "_ddot_r"));
        }
    }
    const auto qd = model.qd();
    ExVector qd_h;
    for (const auto& v : out.qd_r) qd_h.push_back(v / 2);
    const ExVector qdd_r(out.qdd_r.begin(), out.qdd_r.end());
    const TwoVelocityMotion m = outward(model, ExVector(qd.begin(), qd.end()), qd_h, qdd_r, keep);
    Regressor y = regressor_from_wrenches(
        model, m.frames,
        [&](size_t i) {
            const Vec3 &w = m.w[i], &w_h = m.w_h[i];
            return unit_wrenches(m.a[i], m.spin[i], m.wd[i],
                                 [&](const Mat3& E) { return polarized_cross(w, w_h, mul(E, w), mul(E, w_h)); },
                                 keep);
        },
        qdd_r, keep, form);
    if (y.standard.size() != r.standard.size())
        throw std::logic_error("adaptive regressor: the parameters differ from the standard regressor's");
    for (size_t c = 0; c < r.standard.size(); ++c)
        if (y.standard[c].name != r.standard[c].name)
            throw std::logic_error("adaptive regressor: parameter " + y.standard[c].name + " in place of " +
                                   r.standard[c].name);
    out.Y = std::move(y.Y);
    return out;
}

}  // namespace

AdaptiveRegressor adaptive_regressor(const Model& model, const Regressor& r, RegressorForm form,
                                     const AdaptiveRegressor* symbols_of) {
    return adaptive_with(model, r, form, symbols_of, Keep(nullptr));
}

Program adaptive_regressor_program(const Model& model, const Regressor& r, const AdaptiveRegressor& symbols_of,
                                   RegressorForm form) {
    ProgramBuilder builder("_a");
    const AdaptiveRegressor a = adaptive_with(model, r, form, &symbols_of, Keep(&builder));
    Program p = builder.program();
    for (const auto& row : a.Y) p.outputs.insert(p.outputs.end(), row.begin(), row.end());
    return p;
}

ExMatrix adaptive_base_regressor(const AdaptiveRegressor& a, const BaseParameters& b) {
    ExMatrix Y(a.Y.size());
    for (size_t i = 0; i < a.Y.size(); ++i)
        for (int c : b.independent) Y[i].push_back(a.Y[i][c]);
    return Y;
}

}  // namespace eomgen
