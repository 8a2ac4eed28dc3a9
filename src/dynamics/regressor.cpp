// The standard regressor from the linear form of the Newton–Euler recursion
// (regressor.hpp).
#include "dynamics/regressor.hpp"

#include <array>
#include <utility>
#include <vector>

#include "dynamics/link_motion.hpp"
#include "model/geometry.hpp"
#include "simplification/program_builder.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

// The tensor elements of π in order, as (row, column) of the symmetric tensor.
constexpr std::array<std::pair<int, int>, 6> kTensorElements{{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};
const char* const kTensorNames[6] = {"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

// The inertia tensor about the link frame's origin: I_c + m (|c|² E − c cᵀ).
Mat3 inertia_about_origin(const Link& link) {
    Mat3 I = link.has_inertia ? link.inertia : mat3_zero();
    const ex cc = dot(link.com, link.com);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) I[a][b] += link.mass * ((a == b ? cc : ex(0)) - link.com[a] * link.com[b]);
    return I;
}

}  // namespace

UnitWrenches unit_wrenches(const Vec3& a, const Spin& spin, const Vec3& wd,
                           const std::function<Vec3(const Mat3&)>& gyroscopic, const Keep& keep) {
    const Vec3 zero{0, 0, 0};
    UnitWrenches out;
    out[0] = {a, zero};
    for (int k = 0; k < 3; ++k) {
        Vec3 e{0, 0, 0};
        e[k] = 1;
        out[1 + k] = {keep(spin.times(e, keep)), keep(cross(e, a))};
    }
    for (int t = 0; t < 6; ++t) {
        Mat3 E = mat3_zero();
        E[kTensorElements[t].first][kTensorElements[t].second] = 1;
        E[kTensorElements[t].second][kTensorElements[t].first] = 1;
        out[4 + t] = {zero, keep(add(mul(E, wd), gyroscopic(E)))};
    }
    return out;
}

Regressor regressor_from_wrenches(const Model& model, const std::vector<JointFrames>& frames,
                                  const std::function<UnitWrenches(size_t)>& unit, const ExVector& rotor_acceleration,
                                  const Keep& keep, RegressorForm form) {
    const int n = model.dof();
    const auto q = model.q(), qd = model.qd();

    Regressor r;
    auto add_parameter = [&](const std::string& name, size_t link, const ex& value) {
        const std::string full = name + std::to_string(link + 1);
        r.standard.push_back({full, GiNaC::symbol(full), value, static_cast<int>(link)});
        for (auto& row : r.Y) row.push_back(0);
    };
    r.Y.assign(n, ExVector{});

    // A link's wrench, carried inward through every ancestor joint into column `col`.
    auto carry = [&](size_t link, LinkWrench w, size_t col) {
        for (int k = static_cast<int>(link);;) {
            const Link& l = model.links[k];
            const JointFrames& fr = frames[k];
            const Vec3 nM = add(w.n, cross(fr.r, w.f));  // about the joint point
            const JointDrive d = model.drive(k);  // (a coupled joint: its multiplier times, on its leader)
            if (d.index >= 0) r.Y[d.index][col] += d.scale * (l.joint.type == JointType::Revolute ? dot(fr.z, nM) : dot(fr.z, w.f));
            if (l.parent < 0) break;
            const Vec3 fp = keep(fr.to_parent(w.f, keep));
            w = {fp, keep(add(fr.to_parent(keep(nM), keep), cross(fr.arm(keep), fp)))};
            k = l.parent;
        }
    };

    // The other order: per link, for each joint at or above it (parents' first, then
    // its own), the axis u = z and the arm v = z × (o − M) in the link's frame, so that
    // a wrench (f, n) on the link gives u · n + v · f at that joint. From the parent's
    // (u', v') through the joint (f' = R f, n' = R (n + r × f) + arm × f'):
    //   u = Rᵀ u',   v = Rᵀ (v' + u' × arm) + u × r.
    struct AxisRow {
        int coordinate;
        Vec3 u, v;
    };
    std::vector<std::vector<AxisRow>> rows(form == RegressorForm::ProjectedAxes ? model.links.size() : 0);
    auto project = [&](size_t link, const UnitWrenches& wrenches, size_t first_col) {
        const Link& l = model.links[link];
        const JointFrames& fr = frames[link];
        std::vector<AxisRow>& mine = rows[link];
        if (l.parent >= 0) {
            const Vec3 arm = fr.arm(keep);
            for (const AxisRow& p : rows[static_cast<size_t>(l.parent)]) {
                const Vec3 u = keep(fr.to_child(p.u, keep));
                const Vec3 v = keep(add(fr.to_child(keep(add(p.v, cross(p.u, arm))), keep), cross(u, fr.r)));
                mine.push_back({p.coordinate, u, v});
            }
        }
        const JointDrive d = model.drive(static_cast<int>(link));
        if (d.index >= 0) {
            // (a coupled joint's row, its multiplier times, adds to its leader's entry)
            const Vec3 z = d.scale.is_equal(1) ? fr.z : keep(scale(d.scale, fr.z));
            if (l.joint.type == JointType::Revolute)
                mine.push_back({d.index, z, keep(cross(z, fr.r))});
            else
                mine.push_back({d.index, Vec3{0, 0, 0}, z});
        }
        // Each part kept on its own: parallel axes (the same u) share their moment parts.
        for (const AxisRow& row : mine)
            for (int p = 0; p < 10; ++p)
                r.Y[row.coordinate][first_col + p] += keep(dot(row.u, wrenches[p].n)) + keep(dot(row.v, wrenches[p].f));
    };

    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        const Mat3 I = inertia_about_origin(link);
        keep.section("link '" + link.name + (form == RegressorForm::ProjectedAxes
                                                 ? "': its parameters' wrenches, projected on the joint axes above it"
                                                 : "': its parameters' wrenches, carried to the base"));
        const UnitWrenches wrenches = unit(i);
        add_parameter("m", i, link.mass);
        const char* const first_moment[3] = {"mcx", "mcy", "mcz"};
        for (int k = 0; k < 3; ++k) add_parameter(first_moment[k], i, link.mass * link.com[k]);
        for (int t = 0; t < 6; ++t) add_parameter(kTensorNames[t], i, I[kTensorElements[t].first][kTensorElements[t].second]);
        const size_t first_col = r.standard.size() - 10;
        if (form == RegressorForm::ProjectedAxes)
            project(i, wrenches, first_col);
        else
            for (int p = 0; p < 10; ++p) carry(i, wrenches[p], first_col + p);
    }

    // The joints' own parameters, each a column with one entry.
    for (size_t i = 0; i < model.links.size(); ++i) {
        const int qi = model.coordinate_index(static_cast<int>(i));
        if (qi < 0) continue;
        const Joint& j = model.links[i].joint;
        auto joint_column = [&](const char* name, const ex& value, const ex& entry) {
            add_parameter(name, i, value);
            r.Y[qi].back() = entry;
        };
        if (j.rotor) joint_column("Ia", reflected_inertia(j), rotor_acceleration[qi]);
        ex viscous = j.damping ? *j.damping : ex(0);
        if (j.friction) viscous += j.friction->viscous;
        if (j.damping || (j.friction && !j.friction->viscous.is_zero())) joint_column("fv", viscous, qd[qi]);
        if (j.friction && !j.friction->coulomb.is_zero()) {
            const Friction& f = *j.friction;
            joint_column("fc", f.coulomb,
                         f.model == CoulombModel::Smooth ? GiNaC::tanh(qd[qi] / f.smoothing) : GiNaC::csgn(qd[qi]));
        }
        if (j.spring_stiffness) joint_column("k", *j.spring_stiffness, q[qi] - j.spring_rest);
    }
    return r;
}

namespace {

// The standard regressor, its intermediate quantities kept by `keep` (plain
// expressions, or the temporaries of a program).
Regressor regressor_with(const Model& model, const Keep& keep, RegressorForm form) {
    const auto qd = model.qd(), qdd = model.qdd();
    RecursionState st;
    st.qd.assign(qd.begin(), qd.end());
    st.qdd.assign(qdd.begin(), qdd.end());
    const OutwardMotion motion = outward_pass(model, st, keep, [](size_t, const OutwardMotion&) {});
    return regressor_from_wrenches(
        model, motion.frames,
        [&](size_t i) {
            const Vec3& w = motion.w[i];
            return unit_wrenches(motion.a[i], motion.spin[i], motion.wd[i],
                                 [&](const Mat3& E) { return cross(w, mul(E, w)); }, keep);
        },
        ExVector(qdd.begin(), qdd.end()), keep, form);
}

}  // namespace

Regressor standard_regressor(const Model& model, RegressorForm form) {
    return regressor_with(model, Keep(nullptr), form);
}

Program standard_regressor_program(const Model& model, RegressorForm form) {
    ProgramBuilder builder("_y");
    const Regressor r = regressor_with(model, Keep(&builder), form);
    Program p = builder.program();
    for (const auto& row : r.Y) p.outputs.insert(p.outputs.end(), row.begin(), row.end());
    return p;
}

ExVector standard_values(const Regressor& r) {
    ExVector v;
    for (const auto& p : r.standard) v.push_back(p.value);
    return v;
}

}  // namespace eomgen
