// Symbolic recursive Newton–Euler (Luh, Walker & Paul, "On-line computational
// scheme for mechanical manipulators", ASME J. Dyn. Sys. Meas. Control 102, 1980;
// J. J. Craig, "Introduction to Robotics", 3rd ed., §6.5, eqs. 6.45–6.53), over a
// tree of revolute, prismatic and fixed joints, every quantity of link i in link
// frame i. Craig's recursion assumes modified DH (joint axis i = z_i, the joint
// frame's origin fixed in the parent); here each link is placed by the model's
// general X_i = X_parent · pre · Joint(q) · post, which is handled by two fixed
// offsets:
//   s = pre.p               parent origin -> joint point J, parent frame (fixed in the parent),
//   r = post.Rᵀ post.p      moved joint origin M -> link origin o_i, link frame (fixed in the link),
//   z = post.Rᵀ axis        the joint axis in the link frame (constant: Joint(q) leaves it fixed),
//   ⁱR_p = post.Rᵀ · Joint(q)ᵀ · pre.Rᵀ, applied factor by factor (a rotation about
//                          a coordinate axis costs 4 multiplications; constant
//                          factors are usually signed permutations, costing none).
// Outward (base acceleration −g carries gravity, Craig §6.5):
//   ω_i = ⁱR_p ω_p + q̇ z,   ω̇_i = ⁱR_p ω̇_p + (ⁱR_p ω_p) × q̇ z + q̈ z        (revolute)
//   a_J = a_p + U_p s,  U = [ω̇×] + [ω×]²                                    (parent frame)
//   a_M = ⁱR_p a_J  (+ U_i q z + 2 ω_i × q̇ z + q̈ z for a prismatic joint)
//   a_i = a_M + U_i r,   a_ci = a_i + U_i c_i
//   F_i = m_i a_ci,   N_i = I_i ω̇_i + ω_i × (I_i ω_i)                         (about the centre)
// Inward (children first):
//   f_i = F_i + Σ_ch ⁱR_ch f_ch
//   n_i = N_i + c_i × F_i + Σ_ch [ⁱR_ch n_M,ch + (M_ch − o_i) × ⁱR_ch f_ch]  (about o_i)
//   n_M,i = n_i + r × f_i                                                    (about the joint point)
//   τ_i = z · n_M,i (revolute) or z · f_i (prismatic).
// U packs the products ω_a ω_b once per link (Khalil & Dombre, "Modeling,
// Identification and Control of Robots", §9.5); with a diagonal inertia tensor the
// gyroscopic term reuses them: ω × Iω = ((I_zz − I_yy) ω_y ω_z, ...).
#include "dynamics/newton_euler.hpp"

#include <chrono>
#include <set>

#include "dynamics/generalized_forces.hpp"
#include "dynamics/link_motion.hpp"
#include "kinematics/kinematics.hpp"
#include "model/bake.hpp"
#include "model/geometry.hpp"
#include "simplification/program_builder.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


void collect_symbols(const ex& e, std::set<ex, GiNaC::ex_is_less>& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        out.insert(e);
        return;
    }
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

// The program restricted to the temporaries `outputs` need (every component of
// the recursion is defined, τ uses only some), renamed prefix0, prefix1, ...
Program live_part(const Program& p, const std::vector<ex>& outputs, const std::string& prefix) {
    std::set<ex, GiNaC::ex_is_less> live;
    for (const auto& o : outputs) collect_symbols(o, live);
    std::vector<bool> needed(p.temps.size(), false);
    for (size_t k = p.temps.size(); k-- > 0;) {
        if (!live.count(p.temps[k])) continue;
        needed[k] = true;
        collect_symbols(p.definitions[k], live);
    }
    Program out;
    GiNaC::exmap rename;
    for (size_t k = 0; k < p.temps.size(); ++k) {
        if (!needed[k]) continue;
        GiNaC::symbol t(prefix + std::to_string(out.temps.size()));
        out.definitions.push_back(p.definitions[k].subs(rename, GiNaC::subs_options::no_pattern));
        out.temps.push_back(t);
        if (const TempNote* note = p.note(p.temps[k])) out.notes[t] = *note;
        rename[p.temps[k]] = t;
    }
    for (const auto& o : outputs) out.outputs.push_back(o.subs(rename, GiNaC::subs_options::no_pattern));
    return out;
}

bool is_diagonal(const Mat3& I) {
    return I[0][1].is_zero() && I[0][2].is_zero() && I[1][2].is_zero() && I[1][0].is_zero() && I[2][0].is_zero() &&
           I[2][1].is_zero();
}

// ω × (I ω).
Vec3 gyroscopic(const Mat3& I, const Vec3& w, const Spin& spin, const Keep& keep) {
    if (is_diagonal(I))
        return keep(Vec3{keep(I[2][2] - I[1][1]) * spin.P[1][2], keep(I[0][0] - I[2][2]) * spin.P[0][2],
                         keep(I[1][1] - I[0][0]) * spin.P[0][1]});
    return keep(cross(w, keep(mul(I, w))));
}

struct Result {
    ExVector tau;
    std::vector<Vec3> f, n;  // per link, link frame: the parent's force on it and moment about o_i
};

Result recursion(const Model& model, const RecursionState& st, const Keep& keep) {
    const size_t nl = model.links.size();
    // The generated code shows the recursion link by link (names as in Craig §6.5:
    // w ω, wd ω̇, a the frame's and ac the centre of mass's acceleration, F and N
    // the inertial force and moment, f and n those of the parent on the link; 1-based
    // link numbers in model order).
    auto inward = [&](size_t i) { return "link '" + model.links[i].name + "': force and moment from its parent"; };
    auto label = [](const std::string& quantity, size_t i) { return quantity + std::to_string(i + 1); };
    const Vec3 zero{0, 0, 0};

    // Outward: the motion, then per link the inertial force and moment.
    std::vector<Vec3> F(nl), n(nl);
    std::vector<Vec3> external_force(nl, zero);  // the loads' forces, link axes
    const OutwardMotion motion = outward_pass(model, st, keep, [&](size_t i, const OutwardMotion& m) {
        const Link& link = model.links[i];
        const Vec3 ac = keep(add(m.a[i], m.spin[i].times(link.com, keep)));
        F[i] = keep(scale(link.mass, ac));
        const Vec3 N = link.has_inertia
                           ? keep(add(keep(mul(link.inertia, m.wd[i])), gyroscopic(link.inertia, m.w[i], m.spin[i], keep)))
                           : zero;
        keep.name(ac, label("ac", i));
        keep.name(F[i], label("F", i));
        keep.name(N, label("N", i));
        n[i] = add(N, keep(cross(link.com, F[i])));  // completed by the children below
        if (st.loads) {
            // External loads on the link take their part of F and N off what the
            // parent must supply: in link axes, base-axis ones carried down the chain.
            std::vector<size_t> path;
            for (int k = static_cast<int>(i); k >= 0; k = model.links[static_cast<size_t>(k)].parent)
                path.push_back(static_cast<size_t>(k));
            auto in_link_axes = [&](Vec3 v) {
                for (size_t k = path.size(); k-- > 0;) v = m.frames[path[k]].to_child(v, keep);
                return v;
            };
            for (const Load& load : model.loads) {
                if (load.link != static_cast<int>(i)) continue;
                const Vec3 force = load.link_axes || is_zero(load.force) ? load.force : in_link_axes(load.force);
                const Vec3 torque = load.link_axes || is_zero(load.torque) ? load.torque : in_link_axes(load.torque);
                external_force[i] = add(external_force[i], force);
                n[i] = sub(n[i], add(torque, keep(cross(load.point, force))));
            }
        }
    });
    const std::vector<JointFrames>& frames = motion.frames;

    // Inward.
    Result res;
    res.f.assign(nl, zero);
    res.n.assign(nl, zero);
    res.tau.assign(model.dof(), 0);
    std::vector<Vec3> f = F;
    for (size_t i = 0; i < nl; ++i)
        if (!is_zero(external_force[i])) f[i] = sub(f[i], external_force[i]);
    for (size_t i = nl; i-- > 0;) {
        const Link& link = model.links[i];
        const JointFrames& fr = frames[i];
        keep.section(inward(i));
        f[i] = keep(f[i]);
        n[i] = keep(n[i]);
        keep.name(f[i], label("f", i));
        keep.name(n[i], label("n", i));
        res.f[i] = f[i];
        res.n[i] = n[i];
        const Vec3 nM = keep(add(n[i], cross(fr.r, f[i])));
        const JointDrive drive = model.drive(static_cast<int>(i));
        const int qi = drive.index;
        if (qi >= 0 && !link.joint.mimic) {
            ex t = link.joint.type == JointType::Revolute ? dot(fr.z, nM) : dot(fr.z, f[i]);
            if (st.springs && link.joint.spring_stiffness)
                t += *link.joint.spring_stiffness * (link.joint.q - link.joint.spring_rest);
            t += reflected_inertia(link.joint) * st.qdd[qi];  // the rotor (equations.hpp)
            if (st.damping) t += joint_dissipation(link.joint, st.qd[qi]);
            res.tau[qi] = keep(res.tau[qi] + t);
        } else if (qi >= 0) {
            // A coupled joint's torque reaches its leader through the coupling (Sᵀ τ);
            // it has no spring, damping, rotor or friction of its own.
            const ex t = link.joint.type == JointType::Revolute ? dot(fr.z, nM) : dot(fr.z, f[i]);
            res.tau[qi] = keep(res.tau[qi] + drive.scale * keep(t));
        }
        if (link.parent >= 0) {
            const Vec3 fp = fr.to_parent(f[i], keep);
            const Vec3 nMp = fr.to_parent(nM, keep);
            const Vec3 arm = fr.arm(keep);
            f[link.parent] = add(f[link.parent], fp);
            n[link.parent] = add(n[link.parent], add(nMp, keep(cross(arm, fp))));
        }
    }
    keep.section("");
    return res;
}

}  // namespace

Program newton_euler_tau_program(const Model& model_in, const NewtonEulerOptions& options) {
    const Model model = substitute_into_model(model_in, options.substitutions);
    ProgramBuilder builder("_ne");
    const Keep keep(&builder);
    RecursionState st;
    const auto qd = model.qd(), qdd = model.qdd();
    st.qd.assign(qd.begin(), qd.end());
    st.qdd.assign(qdd.begin(), qdd.end());
    st.gravity = st.springs = st.damping = options.with_gravity;
    st.loads = options.with_gravity && options.with_loads;
    const Result r = recursion(model, st, keep);
    return live_part(builder.program(), r.tau, options.prefix);
}

namespace {

// The derivation proper; `budget` > 0 bounds the canonical forms (TrigFormTooLarge).
Dynamics derive(const Model& model, bool simplify, size_t budget) {
    const auto t_start = Clock::now();
    const int n = model.dof();
    const auto q = model.q(), qd = model.qd(), qdd = model.qdd();
    Dynamics d;
    d.method = Method::NewtonEuler;
    d.simplified = simplify;
    auto canon = [&](const ex& e) { return d.simplified ? trig_canonical(e, budget) : e; };
    const Keep plain(nullptr);
    const ExVector zeros(n, ex(0));
    const ExVector qd_v(qd.begin(), qd.end()), qdd_v(qdd.begin(), qdd.end());

    // τ and the reactions at the full state.
    auto t0 = Clock::now();
    const Result full = recursion(model, RecursionState{qd_v, qdd_v, true, true, true}, plain);
    d.tau.resize(n);
    for (int i = 0; i < n; ++i) d.tau[i] = canon(full.tau[i]);
    const Kinematics kin = forward_kinematics(model);
    if (!model.loads.empty()) {
        d.Q = generalized_forces(model, kin);
        for (auto& e : d.Q) e = canon(e);
    }
    d.reactions.resize(model.links.size());
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Mat3& R = kin.links[i].R;  // link frame -> base frame
        const Vec3 f = mul(R, full.f[i]), m = mul(R, full.n[i]);
        for (int c = 0; c < 3; ++c) {
            d.reactions[i].force[c] = canon(f[c]);
            d.reactions[i].moment[c] = canon(m[c]);
        }
    }
    d.timings.emplace_back("recursion at (q, qd, qdd) and reactions", seconds_since(t0));

    // G = τ(q, 0, 0): gravity and springs; H = τ(q, q̇, 0) without gravity.
    t0 = Clock::now();
    const Result g = recursion(model, RecursionState{zeros, zeros, true, true, false, false}, plain);
    const Result h = recursion(model, RecursionState{qd_v, zeros, false, false, false, false}, plain);
    d.G.resize(n);
    d.H.resize(n);
    for (int i = 0; i < n; ++i) {
        d.G[i] = canon(g.tau[i]);
        d.H[i] = canon(h.tau[i]);
    }
    d.timings.emplace_back("G and H", seconds_since(t0));

    // M by unit accelerations (Walker & Orin's method 1): column j = τ(q, 0, e_j)
    // without gravity; the lower triangle, mirrored.
    t0 = Clock::now();
    d.M.assign(n, ExVector(n, 0));
    for (int j = 0; j < n; ++j) {
        ExVector e(n, ex(0));
        e[j] = 1;
        const Result col = recursion(model, RecursionState{zeros, e, false, false, false, false}, plain);
        for (int i = j; i < n; ++i) d.M[i][j] = d.M[j][i] = canon(col.tau[i]);
    }
    d.timings.emplace_back("mass matrix", seconds_since(t0));

    // D from the shared definition; M already holds the rotors (the recursion adds r² J_m q̈).
    d.D.assign(n, 0);
    for (int i = 0; i < n; ++i) d.D[i] = joint_dissipation(model.coordinate(i), qd[i]);

    t0 = Clock::now();
    christoffel_terms(model, d, budget);
    d.timings.emplace_back("Christoffel symbols and C", seconds_since(t0));

    t0 = Clock::now();
    ex T = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) T += qd[i] * d.M[i][j] * qd[j];
    d.T = canon(T / 2);
    d.V = canon(potential_energy(model, kin));
    d.timings.emplace_back("energies", seconds_since(t0));
    t0 = Clock::now();
    remove_rounding_noise(d);
    d.timings.emplace_back("rounding noise", seconds_since(t0));
    d.timings.emplace_back("total", seconds_since(t_start));
    return d;
}

}  // namespace

Dynamics derive_newton_euler(const Model& model, const DeriveOptions& options) {
    return derive_in_form(model, options.simplify,
                          [&](bool simplify, size_t budget) { return derive(model, simplify, budget); });
}

}  // namespace eomgen
