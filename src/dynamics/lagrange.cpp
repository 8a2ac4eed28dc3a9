#include "dynamics/lagrange.hpp"

#include <chrono>
#include <stdexcept>

#include "dynamics/composite_rigid_body.hpp"
#include "dynamics/generalized_forces.hpp"
#include "kinematics/kinematics.hpp"
#include "model/geometry.hpp"
#include "simplification/cse.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/trig_canonical.hpp"

namespace eomgen {

using GiNaC::ex;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

ex quadratic_form(const Vec3& a, const Mat3& I, const Vec3& b) { return dot(a, mul(I, b)); }

}  // namespace

ex time_derivative(const Model& model, const ex& e) {
    ex r = 0;
    const auto q = model.q(), qd = model.qd(), qdd = model.qdd();
    for (int j = 0; j < model.dof(); ++j) r += e.diff(q[j]) * qd[j] + e.diff(qd[j]) * qdd[j];
    return r;
}

bool small_enough_to_simplify(const Model& model) {
    if (model.dof() <= 4) return true;
    // Planar chains: the closed form of an 8-link arm already fills pages and takes
    // longer than every output of it kept shared (3.4 s against 0.5 s).
    if (model.dof() > 7) return false;
    // A planar (or SCARA-like) chain: every joint axis parallel to the first.
    const Kinematics k = forward_kinematics(model);
    const Vec3& first = k.links[model.coordinate_links[0]].joint_axis;
    for (int l : model.coordinate_links)
        if (!equal(k.links[l].joint_axis, first)) return false;
    return true;
}

namespace {

// The steps of the derivation; `budget` > 0 bounds the canonical forms (TrigFormTooLarge).

// Mass matrix from the link Jacobians (lower triangle, mirrored) for the closed
// form. Kept shared (large models), M is taken from the composite-rigid-body
// recursion instead: the same matrix as a graph of O(n²) nodes, where the
// Jacobian sums have O(n³), so that its Christoffel symbols below cost O(n³)
// instead of O(n⁴) (5.6 s against 19 s at 15 joints). With D (damping, friction).
void mass_matrix_step(const Model& model, const Kinematics& kin, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto qd = model.qd();
    d.M.assign(n, ExVector(n, 0));
    if (!d.simplified) {
        const std::vector<ex> lower = inline_program(composite_rigid_body_mass_matrix(model));
        size_t k = 0;
        for (int a = 0; a < n; ++a)
            for (int b = 0; b <= a; ++b, ++k) d.M[a][b] = d.M[b][a] = lower[k];
        // The recursion's diagonal holds the reflected rotor inertias already.
        d.D.assign(n, 0);
        for (int i = 0; i < n; ++i) d.D[i] = joint_dissipation(model.coordinate(i), qd[i]);
        return;
    }
    for (int a = 0; a < n; ++a)
        for (int b = 0; b <= a; ++b) {
            ex m = 0;
            for (size_t i = 0; i < model.links.size(); ++i) {
                const Link& link = model.links[i];
                const LinkKinematics& lk = kin.links[i];
                if (!kin.moves[i][a] || !kin.moves[i][b]) continue;
                if (!link.mass.is_zero()) m += link.mass * dot(lk.Jv[a], lk.Jv[b]);
                if (link.has_inertia) m += quadratic_form(lk.Jw_body[a], link.inertia, lk.Jw_body[b]);
            }
            m = trig_canonical(m, budget);
            d.M[a][b] = m;
            d.M[b][a] = m;
        }
    // Reflected rotor inertias on the diagonal, and D (damping and friction).
    add_actuator_terms(model, d);
}

// Potential energy (gravity and springs) and G = ∂V/∂q.
void gravity_step(const Model& model, const Kinematics& kin, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto q = model.q();
    const ex V = potential_energy(model, kin);
    d.V = d.simplified ? trig_canonical(V, budget) : V;
    d.G.assign(n, 0);
    if (d.simplified) {
        for (int i = 0; i < n; ++i) d.G[i] = trig_canonical(d.V.diff(q[i]), budget);
    } else {
        // V is shared (unexpanded): differentiate it without unsharing it.
        const auto dV = differentiate_shared({d.V}, q);
        for (int i = 0; i < n; ++i) d.G[i] = dV[i][0];
    }
}

// Christoffel symbols of M: C_ij = Σ_k Γ_ijk q̇_k, H = C q̇.
void coriolis_step(const Model& model, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto qd = model.qd();
    christoffel_terms(model, d, budget);
    d.H.assign(n, 0);
    for (int i = 0; i < n; ++i) {
        ex h = 0;
        for (int j = 0; j < n; ++j) h += d.C[i][j] * qd[j];
        d.H[i] = d.simplified ? trig_canonical(h, budget) : h;
    }
}

// The loads' generalized forces (by virtual work) and the torques (D was set with M).
void torque_step(const Model& model, const Kinematics& kin, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto qdd = model.qdd();
    if (!model.loads.empty()) {
        d.Q = generalized_forces(model, kin);
        if (d.simplified)
            for (auto& e : d.Q) e = trig_canonical(e, budget);
    }
    d.tau.assign(n, 0);
    for (int i = 0; i < n; ++i) {
        ex t = d.H[i] + d.G[i] + d.D[i] - (d.Q.empty() ? ex(0) : d.Q[i]);
        for (int j = 0; j < n; ++j) t += d.M[i][j] * qdd[j];
        d.tau[i] = d.simplified ? trig_canonical(t, budget) : t;
    }
}

// T = Σ ½ m v·v + ½ ωᵀ I ω with v and ω from the time derivatives of the link
// placements (independent of the Jacobians that built M), and the rotors' ½ r² J_m q̇².
ex kinetic_energy_of_motion(const Model& model, const Kinematics& kin) {
    const auto qd = model.qd();
    ex T = 0;
    for (size_t i = 0; i < model.links.size(); ++i) {
        const Link& link = model.links[i];
        const LinkKinematics& lk = kin.links[i];
        if (!link.mass.is_zero()) {
            Vec3 v;
            for (int c = 0; c < 3; ++c) v[c] = time_derivative(model, lk.com[c]);
            T += link.mass * dot(v, v) / 2;
        }
        if (link.has_inertia) {
            Mat3 Rdot;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) Rdot[r][c] = time_derivative(model, lk.R[r][c]);
            const Mat3 W = mul(transpose(lk.R), Rdot);  // [ω]× in link axes
            const Vec3 w{W[2][1], W[0][2], W[1][0]};
            T += quadratic_form(w, link.inertia, w) / 2;
        }
    }
    for (int i = 0; i < model.dof(); ++i) T += reflected_inertia(model.coordinate(i)) * qd[i] * qd[i] / 2;
    return T;
}

// Kinetic energy; for the closed form also the literal Euler–Lagrange steps, checked
// against the structured result.
void kinetic_energy_step(const Model& model, const Kinematics& kin, Dynamics& d, size_t budget) {
    const int n = model.dof();
    const auto q = model.q(), qd = model.qd();
    if (!d.simplified) {
        ex T = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) T += qd[i] * d.M[i][j] * qd[j];
        d.T = T / 2;
        return;
    }
    auto canonical = [budget](const ex& e) { return trig_canonical(e, budget); };
    d.T = canonical(kinetic_energy_of_motion(model, kin));
    const ex L = d.T - d.V;
    for (int i = 0; i < n; ++i) {
        LagrangeSteps s;
        s.dL_dqd = canonical(L.diff(qd[i]));
        s.ddt_dL_dqd = canonical(time_derivative(model, s.dL_dqd));
        s.dL_dq = canonical(L.diff(q[i]));
        s.tau = canonical(s.ddt_dL_dqd - s.dL_dq + d.D[i] - (d.Q.empty() ? ex(0) : d.Q[i]));
        // Exactly equal for exact data; equal up to round-off for floating-point data.
        if (!trig_equal(s.tau, d.tau[i]))
            throw std::logic_error("internal error: the literal Lagrange equation " + std::to_string(i + 1) +
                                   " disagrees with the structured derivation");
        d.steps.push_back(s);
    }
}

// The derivation proper, step by step, each timed.
Dynamics derive(const Model& model, bool simplify, size_t budget) {
    const auto t_start = Clock::now();
    Dynamics d;
    d.method = Method::Lagrange;
    d.simplified = simplify;
    auto t0 = Clock::now();
    const Kinematics kin = forward_kinematics(model);
    d.timings.emplace_back("kinematics", seconds_since(t0));
    t0 = Clock::now();
    mass_matrix_step(model, kin, d, budget);
    d.timings.emplace_back("mass matrix", seconds_since(t0));
    t0 = Clock::now();
    gravity_step(model, kin, d, budget);
    d.timings.emplace_back("potential energy and G", seconds_since(t0));
    t0 = Clock::now();
    coriolis_step(model, d, budget);
    d.timings.emplace_back("Christoffel symbols, C and H", seconds_since(t0));
    torque_step(model, kin, d, budget);
    t0 = Clock::now();
    kinetic_energy_step(model, kin, d, budget);
    d.timings.emplace_back("kinetic energy", seconds_since(t0));
    t0 = Clock::now();
    remove_rounding_noise(d);
    d.timings.emplace_back("rounding noise", seconds_since(t0));
    d.timings.emplace_back("total", seconds_since(t_start));
    return d;
}

}  // namespace

Dynamics derive_in_form(const Model& model, SimplifyMode mode, const std::function<Dynamics(bool, size_t)>& derive) {
    if (mode == SimplifyMode::Always) return derive(true, 0);
    if (mode == SimplifyMode::Auto && small_enough_to_simplify(model)) {
        // Simplify when the canonical forms stay small; otherwise keep the results shared.
        try {
            return derive(true, 400);
        } catch (const TrigFormTooLarge&) {
        }
    }
    return derive(false, 0);
}

Dynamics derive_lagrange(const Model& model, const DeriveOptions& options) {
    return derive_in_form(model, options.simplify,
                          [&](bool simplify, size_t budget) { return derive(model, simplify, budget); });
}

}  // namespace eomgen
