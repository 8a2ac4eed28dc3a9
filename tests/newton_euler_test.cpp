// The symbolic recursive Newton–Euler (src/dynamics/newton_euler.cpp) against
// independent paths:
//  exam_*:  Lagrange and Newton–Euler agree exactly (trig_is_zero) on the shipped
//           models up to 3 dof; lecture 2's reaction on link 2, m2 (v̇_c2 − g), from
//           differentiating the centre of mass twice; PUMA's τ program size.
//  check_*: randomized: the τ program against the Lagrange τ on every model and on
//           random chains and trees; the reactions against a plain numeric
//           world-frame Newton–Euler written below (Craig §6.5 / Siciliano §7.5) and,
//           at rest, against the total weight.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "kinematics/kinematics.hpp"
#include "model/bake.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/trig_canonical.hpp"
#include "support/compare.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/state_inputs.hpp"
#include "support/test_paths.hpp"

namespace {

using eomgen::Dynamics;
using eomgen::Model;
using eomgen::test::NumericModel;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using GiNaC::ex;

constexpr double kTol = 1e-9;

std::vector<std::string> shipped_models() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(eomgen::test::source_dir() + "/models"))
        if (e.path().extension() == ".yaml" && e.path().stem().extension() != ".expected")
            out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

struct Case {
    std::string name;
    Model model;
};

// Shipped models, random chains and random trees.
std::vector<Case> all_cases() {
    std::vector<Case> cases;
    for (const auto& path : shipped_models()) cases.push_back({path, eomgen::load_model(path)});
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const int n = 2 + static_cast<int>(seed % 4);
        cases.push_back({"random chain " + std::to_string(seed),
                         eomgen::parse_model(eomgen::test::random_chain_yaml(seed, n), "<random chain>")});
    }
    for (unsigned seed = 1; seed <= 4; ++seed)
        cases.push_back({"random tree " + std::to_string(seed),
                         eomgen::parse_model(eomgen::test::random_tree_yaml(seed, 3 + static_cast<int>(seed % 3)),
                                             "<random tree>")});
    return cases;
}

using eomgen::test::Inputs;
using eomgen::test::inputs_of;
using eomgen::test::random_state;

// NaN-safe (+inf when not finite); worst_of keeps a NaN where std::max drops it.
using eomgen::test::rel_err;
using eomgen::test::worst_of;

eomgen::DeriveOptions never_simplify() {
    eomgen::DeriveOptions o;
    o.simplify = eomgen::SimplifyMode::Never;
    return o;
}

// ---------------------------------------------------------------------------
// (a) exact agreement with the Lagrange derivation on the small shipped models.

TEST(NewtonEuler, ExamAgreesSymbolicallyWithLagrangeUpTo3Dof) {
    int compared = 0;
    for (const auto& path : shipped_models()) {
        const Model m = eomgen::load_model(path);
        if (m.dof() > 3) continue;
        SCOPED_TRACE(path);
        const Dynamics L = eomgen::derive_lagrange(m);
        const Dynamics N = eomgen::derive_newton_euler(m);
        EXPECT_EQ(L.method, eomgen::Method::Lagrange);
        EXPECT_EQ(N.method, eomgen::Method::NewtonEuler);
        EXPECT_EQ(eomgen::method_name(L.method), "lagrange");  // the JSON's "method"
        EXPECT_EQ(eomgen::method_name(N.method), "newton-euler");
        EXPECT_TRUE(N.simplified);
        const int n = m.dof();
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) EXPECT_TRUE(eomgen::trig_is_zero(L.M[i][j] - N.M[i][j])) << "M " << i << j;
            EXPECT_TRUE(eomgen::trig_is_zero(L.H[i] - N.H[i])) << "H " << i;
            EXPECT_TRUE(eomgen::trig_is_zero(L.G[i] - N.G[i])) << "G " << i;
            EXPECT_TRUE(eomgen::trig_is_zero(L.tau[i] - N.tau[i])) << "tau " << i;
            EXPECT_TRUE(eomgen::trig_is_zero(L.D[i] - N.D[i])) << "D " << i;
            for (int j = 0; j < n; ++j) EXPECT_TRUE(eomgen::trig_is_zero(L.C[i][j] - N.C[i][j])) << "C " << i << j;
        }
        EXPECT_TRUE(eomgen::trig_is_zero(L.T - N.T));
        EXPECT_TRUE(eomgen::trig_is_zero(L.V - N.V));
        ++compared;
    }
    EXPECT_GE(compared, 4);
}

// ---------------------------------------------------------------------------
// (b) the τ program against the Lagrange τ, numerically.

TEST(NewtonEuler, CheckTauProgramMatchesLagrangeOnAllModelsAndRandomChains) {
    for (const auto& c : all_cases()) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const Dynamics L = eomgen::derive_lagrange(m, never_simplify());
        const eomgen::Program p = eomgen::newton_euler_tau_program(m);
        ASSERT_EQ(p.outputs.size(), static_cast<size_t>(m.dof()));
        Inputs in = inputs_of(m);
        const eomgen::Evaluator ne(eomgen::inline_program(p), in.symbols);
        const eomgen::Evaluator lagrange(L.tau, in.symbols);
        std::mt19937 rng(11);
        double worst = 0;
        for (int k = 0; k < 200; ++k) {
            random_state(m, rng, in.values);
            const auto a = ne(in.values), b = lagrange(in.values);
            for (size_t i = 0; i < a.size(); ++i) worst = worst_of(worst, rel_err(a[i], b[i]));
        }
        EXPECT_LE(worst, kTol);
    }
}

TEST(NewtonEuler, CheckBakedProgramMatchesAndWithoutGravityIsMQddPlusH) {
    const Model m = eomgen::load_model(eomgen::test::model_path("puma560.yaml"));
    const Dynamics L = eomgen::derive_lagrange(m, never_simplify());
    eomgen::NewtonEulerOptions baked;
    baked.substitutions = m.default_values();  // everything numeric
    eomgen::NewtonEulerOptions no_gravity;
    no_gravity.with_gravity = false;
    Inputs in = inputs_of(m);
    const eomgen::Evaluator a(eomgen::inline_program(eomgen::newton_euler_tau_program(m, baked)), in.symbols);
    const eomgen::Evaluator b(eomgen::inline_program(eomgen::newton_euler_tau_program(m, no_gravity)), in.symbols);
    std::vector<ex> mh;
    for (int i = 0; i < m.dof(); ++i) mh.push_back(L.tau[i] - L.G[i] - L.D[i]);
    const eomgen::Evaluator lt(L.tau, in.symbols), lmh(mh, in.symbols);
    std::mt19937 rng(5);
    for (int k = 0; k < 50; ++k) {
        random_state(m, rng, in.values);
        const auto ra = a(in.values), rb = b(in.values), ref = lt(in.values), refmh = lmh(in.values);
        for (int i = 0; i < m.dof(); ++i) {
            EXPECT_LE(rel_err(ra[i], ref[i]), kTol);
            EXPECT_LE(rel_err(rb[i], refmh[i]), kTol);
        }
    }
}

// ---------------------------------------------------------------------------
// (c) reactions.

// Base-frame reactions of `d` as evaluators: per link force (3) then moment (3).
std::vector<ex> reaction_components(const Dynamics& d) {
    std::vector<ex> out;
    for (const auto& r : d.reactions) {
        out.insert(out.end(), r.force.begin(), r.force.end());
        out.insert(out.end(), r.moment.begin(), r.moment.end());
    }
    return out;
}

// An independent numeric Newton–Euler in world coordinates (Siciliano et al.,
// "Robotics: Modelling, Planning and Control", §7.5; Craig §6.5 with R = I):
// point accelerations a_P = a_Q + ω̇ × (P − Q) + ω × (ω × (P − Q)) along each link,
// the relative (Coriolis) terms at prismatic joints, then the force and moment
// balance of every link, children first. Per link: the force the parent exerts and
// the moment about the link frame's origin.
struct NumericReactions {
    std::vector<Vector3d> f, n;
};

NumericReactions numeric_reactions(const NumericModel& m, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
    const auto pose = eomgen::test::forward_kinematics(m, q);
    const size_t nl = m.links.size();
    std::vector<Vector3d> w(nl), wd(nl), a(nl), F(nl), N(nl);
    auto along = [](const Vector3d& acc, const Vector3d& om, const Vector3d& omd, const Vector3d& r) -> Vector3d {
        return acc + omd.cross(r) + om.cross(om.cross(r));
    };
    for (size_t i = 0; i < nl; ++i) {
        const auto& L = m.links[i];
        const int p = L.parent;
        const Vector3d wp = p >= 0 ? w[p] : Vector3d::Zero();
        const Vector3d wdp = p >= 0 ? wd[p] : Vector3d::Zero();
        const Vector3d ap = p >= 0 ? a[p] : Vector3d(-m.gravity);
        const Vector3d op = p >= 0 ? pose[p].origin : Vector3d::Zero();
        const double v = L.coordinate >= 0 ? qd[L.coordinate] : 0.0, acc = L.coordinate >= 0 ? qdd[L.coordinate] : 0.0;
        const Vector3d& z = pose[i].axis;
        const Vector3d& M = pose[i].joint_origin;
        Vector3d aM = along(ap, wp, wdp, M - op);  // the parent's point at M
        w[i] = wp;
        wd[i] = wdp;
        if (L.type == eomgen::JointType::Revolute) {
            w[i] = wp + v * z;
            wd[i] = wdp + wp.cross(v * z) + acc * z;
        } else if (L.type == eomgen::JointType::Prismatic) {
            aM += 2 * wp.cross(v * z) + acc * z;
        }
        a[i] = along(aM, w[i], wd[i], pose[i].origin - M);
        const Vector3d ac = along(a[i], w[i], wd[i], pose[i].com - pose[i].origin);
        const Matrix3d I = pose[i].R * L.inertia * pose[i].R.transpose();
        F[i] = L.mass * ac;
        N[i] = I * wd[i] + w[i].cross(I * w[i]) + (pose[i].com - pose[i].origin).cross(F[i]);
    }
    NumericReactions r{F, N};
    for (size_t i = nl; i-- > 0;) {
        const int p = m.links[i].parent;
        if (p < 0) continue;
        r.f[p] += r.f[i];
        r.n[p] += r.n[i] + (pose[i].origin - pose[p].origin).cross(r.f[i]);
    }
    return r;
}

TEST(NewtonEuler, CheckReactionsMatchANumericWorldFrameNewtonEuler) {
    for (const auto& c : all_cases()) {
        if (c.model.dof() > 6) continue;
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const NumericModel nm(m);
        const Dynamics d = eomgen::derive_newton_euler(m, never_simplify());
        ASSERT_EQ(d.reactions.size(), m.links.size());
        Inputs in = inputs_of(m);
        const eomgen::Evaluator ev(reaction_components(d), in.symbols);
        std::mt19937 rng(3);
        const int n = m.dof();
        double worst = 0;
        for (int k = 0; k < 50; ++k) {
            random_state(m, rng, in.values);
            const VectorXd x = Eigen::Map<const VectorXd>(in.values.data(), 3 * n);
            const NumericReactions ref = numeric_reactions(nm, x.head(n), x.segment(n, n), x.tail(n));
            const auto got = ev(in.values);
            for (size_t l = 0; l < m.links.size(); ++l)
                for (int e = 0; e < 3; ++e) {
                    worst = worst_of(worst, rel_err(got[6 * l + e], ref.f[l][e]));
                    worst = worst_of(worst, rel_err(got[6 * l + 3 + e], ref.n[l][e]));
                }
        }
        EXPECT_LE(worst, kTol);
    }
}

TEST(NewtonEuler, CheckAtRestTheBaseReactionBalancesTheTotalWeight) {
    for (const auto& c : all_cases()) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const NumericModel nm(m);
        const Dynamics d = eomgen::derive_newton_euler(m, never_simplify());
        Inputs in = inputs_of(m);
        // Σ over the links hanging from the base of the force on them, and the weight.
        std::vector<ex> base_force{0, 0, 0};
        for (size_t l = 0; l < m.links.size(); ++l)
            if (m.links[l].parent < 0)
                for (int e = 0; e < 3; ++e) base_force[e] += d.reactions[l].force[e];
        Vector3d weight = Vector3d::Zero();
        for (const auto& L : nm.links) weight += L.mass * nm.gravity;
        const eomgen::Evaluator ev(base_force, in.symbols);
        std::mt19937 rng(9);
        for (int k = 0; k < 20; ++k) {
            random_state(m, rng, in.values, /*at_rest=*/true);
            const auto f = ev(in.values);
            for (int e = 0; e < 3; ++e) EXPECT_LE(rel_err(f[e], -weight[e]), kTol) << "component " << e;
        }
    }
}

TEST(NewtonEuler, ExamTwoLinkForceOnLink2IsM2TimesComAccelerationMinusG) {
    // Lecture 2: f_12 + m2 g − m2 v̇_c2 = 0. v̇_c2 by differentiating the centre of
    // mass position twice (chain rule), independent of the recursion.
    const Model m = eomgen::load_model(eomgen::test::model_path("two_link_general.yaml"));
    const Dynamics d = eomgen::derive_newton_euler(m);
    const eomgen::Kinematics k = eomgen::forward_kinematics(m);
    const ex m2 = m.links[1].mass;
    std::vector<ex> diff;
    for (int e = 0; e < 3; ++e) {
        const ex v = eomgen::time_derivative(m, k.links[1].com[e]);
        const ex acc = eomgen::time_derivative(m, v);
        diff.push_back(d.reactions[1].force[e] - m2 * (acc - m.gravity[e]));
        EXPECT_TRUE(eomgen::trig_is_zero(diff.back())) << "component " << e;
    }
    // And at random states, numerically.
    Inputs in = inputs_of(m);
    const eomgen::Evaluator ev(diff, in.symbols);
    std::mt19937 rng(2);
    for (int s = 0; s < 100; ++s) {
        random_state(m, rng, in.values);
        for (double v : ev(in.values)) EXPECT_LE(std::abs(v), kTol);
    }
}

// ---------------------------------------------------------------------------
// (d) size is correctness: PUMA 560, geometry baked, inertial parameters symbolic.

TEST(NewtonEuler, ExamPuma560TauWithBakedGeometryFitsIn300Multiplications) {
    const Model m = eomgen::load_model(eomgen::test::model_path("puma560.yaml"));
    const auto inertial = eomgen::inertial_parameters(m);
    const std::set<std::string> keep(inertial.begin(), inertial.end());
    eomgen::NewtonEulerOptions o;
    for (const auto& p : m.parameters)
        if (!keep.count(p.name) && p.value) o.substitutions[p.symbol] = p.exact_value;
    EXPECT_EQ(o.substitutions.size(), 5u);  // a2, a3, d3, d4, g
    const eomgen::Program p = eomgen::newton_euler_tau_program(m, o);
    const eomgen::OperationCount c = eomgen::count_operations(p);
    RecordProperty("multiplications", static_cast<int>(c.multiplications));
    RecordProperty("additions", static_cast<int>(c.additions));
    EXPECT_LE(c.multiplications, 300);
    EXPECT_LE(c.additions, 400);
    EXPECT_EQ(c.divisions, 0);
    EXPECT_LE(c.calls, 12);  // one sine and one cosine per joint at most
    // Each sine and cosine once.
    std::set<ex, GiNaC::ex_is_less> calls;
    for (const auto& def : p.definitions)
        if (GiNaC::is_a<GiNaC::function>(def)) {
            EXPECT_TRUE(calls.insert(def).second);
        }
}

}  // namespace
