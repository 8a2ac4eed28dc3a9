// External loads (`loads:`, dynamics/generalized_forces.hpp): Q = Jᵀ F by virtual
// work in the Lagrange derivation, the loads inside the Newton–Euler recursion, and
// the generated programs' τ = M q̈ + H + G + D − Q.
//
// Oracles: Q typed by hand for the planar arm (tests/loads/*.expected.yaml); for
// random CAD chains with loads in base and link axes, Q from central differences of
// the load points' positions and of the link rotations of the independent numeric
// forward kinematics (support/numeric_rne), and τ from the numeric Newton–Euler.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model.hpp"
#include "planning/code_plan.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/run_command.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

std::string loads_file(const std::string& f) { return test::source_dir() + "/tests/loads/" + f; }

std::string number(std::mt19937& rng, double lo, double hi) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.8g", test::uniform(rng, lo, hi));
    return buf;
}

std::string vec(std::mt19937& rng, double lo, double hi) {
    return "[" + number(rng, lo, hi) + ", " + number(rng, lo, hi) + ", " + number(rng, lo, hi) + "]";
}

// A random CAD chain with three loads: a force at a point (base axes), a force and
// a torque in link axes, and a torque alone; the first force symbolic (Fx, Fy, Fz).
Model loaded_chain(unsigned seed, int joints) {
    std::string yaml = test::random_cad_chain_yaml(seed, joints);
    const Model plain = parse_model(yaml, "chain.yaml");
    std::mt19937 rng(seed + 1000);
    auto link = [&]() { return plain.links[static_cast<size_t>(test::uniform_int(rng, 0, static_cast<int>(plain.links.size()) - 1))].name; };
    // The symbolic force's parameters go into the parameter block.
    const size_t at = yaml.find("parameters:\n");
    const std::string params = "  Fx: " + number(rng, -5, 5) + "\n  Fy: " + number(rng, -5, 5) + "\n  Fz: " + number(rng, -5, 5) + "\n";
    if (at != std::string::npos)
        yaml.insert(at + 12, params);
    else
        yaml = "parameters:\n" + params + yaml;
    yaml += "loads:\n";
    yaml += "  - {link: " + plain.links.back().name + ", force: [Fx, Fy, Fz], at: " + vec(rng, -0.3, 0.3) + "}\n";
    yaml += "  - {link: " + link() + ", force: " + vec(rng, -4, 4) + ", at: " + vec(rng, -0.2, 0.2) +
            ", torque: " + vec(rng, -1, 1) + ", axes: link}\n";
    yaml += "  - {link: " + link() + ", torque: " + vec(rng, -1, 1) + "}\n";
    return parse_model(yaml, "loaded_chain.yaml");
}

Vector3d to_vector(const Vec3& v, const GiNaC::exmap& values) {
    return {test::evaluate(v[0], values), test::evaluate(v[1], values), test::evaluate(v[2], values)};
}

// Q at q by central differences of the numeric forward kinematics.
VectorXd numeric_generalized_forces(const Model& model, const test::NumericModel& nm, const VectorXd& q) {
    const GiNaC::exmap values = test::parameter_values(model);
    const int n = nm.dof();
    VectorXd Q = VectorXd::Zero(n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const auto P = test::forward_kinematics(nm, qp), Mi = test::forward_kinematics(nm, qm), C = test::forward_kinematics(nm, q);
        for (const Load& load : model.loads) {
            const size_t l = static_cast<size_t>(load.link);
            const Vector3d at = to_vector(load.point, values);
            Vector3d force = to_vector(load.force, values), torque = to_vector(load.torque, values);
            if (load.link_axes) {
                force = C[l].R * force;
                torque = C[l].R * torque;
            }
            const Vector3d dp = ((P[l].origin + P[l].R * at) - (Mi[l].origin + Mi[l].R * at)) / (2 * h);
            const Eigen::Matrix3d W = (P[l].R - Mi[l].R) / (2 * h) * C[l].R.transpose();  // [ω_j]×
            const Vector3d w(W(2, 1), W(0, 2), W(1, 0));
            Q[j] += force.dot(dp) + torque.dot(w);
        }
    }
    return Q;
}

TEST(GeneralizedForces, ExamTipForceTorqueAndFollowerForceTypedByHand) {
    const auto r = test::run_command(test::eomgen_binary() + " check '" + loads_file("two_link_tip_force.yaml") + "' '" +
                                     loads_file("two_link_tip_force.expected.yaml") + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("2 entries checked: 2 ok, 0 differ"), std::string::npos) << r.output;
}

TEST(GeneralizedForces, RandomChainsQMatchesVirtualWorkByDifferences) {
    for (unsigned seed : {3u, 11u, 29u}) {
        SCOPED_TRACE(seed);
        const Model model = loaded_chain(seed, 4);
        const test::NumericModel nm(model);
        const Dynamics d = derive_lagrange(model);
        ASSERT_EQ(d.Q.size(), static_cast<size_t>(model.dof()));
        const GiNaC::exmap values = test::parameter_values(model);
        std::mt19937 rng(seed);
        for (int k = 0; k < 4; ++k) {
            const VectorXd q = test::random_vector(rng, model.dof(), 1.5);
            GiNaC::exmap at = values;
            for (int i = 0; i < model.dof(); ++i) at[model.coordinate(i).q] = q[i];
            const VectorXd expected = numeric_generalized_forces(model, nm, q);
            for (int i = 0; i < model.dof(); ++i)
                EXPECT_NEAR(test::evaluate(d.Q[static_cast<size_t>(i)], at), expected[i], 1e-6 * (1 + expected.norm()))
                    << "Q" << i + 1;
        }
    }
}

// The plan's chosen inverse_dynamics (what --cpp prints) and the Newton–Euler
// derivation: τ = numeric RNE − Q; gravity() stays ∂V/∂q without the loads.
TEST(GeneralizedForces, RandomChainsTauOfBothMethodsAndTheGeneratedPrograms) {
    for (unsigned seed : {5u, 17u}) {
        SCOPED_TRACE(seed);
        const Model model = loaded_chain(seed, 5);
        const test::NumericModel nm(model);
        const Dynamics lagrange = derive_lagrange(model);
        const Dynamics ne = derive_newton_euler(model);
        const CodePlan plan = plan_code(model, lagrange);
        const test::DynamicsEvaluator lagrange_values(model, lagrange), ne_values(model, ne);
        const Program id = complete_program(plan, plan.inverse_dynamics, plan.inverse_dynamics.best());
        const Program g = complete_program(plan, plan.gravity, plan.gravity.best());
        const GiNaC::exmap values = test::parameter_values(model);
        std::mt19937 rng(seed);
        for (int k = 0; k < 3; ++k) {
            const VectorXd q = test::random_vector(rng, model.dof(), 1.5), qd = test::random_vector(rng, model.dof(), 1),
                           qdd = test::random_vector(rng, model.dof(), 1);
            GiNaC::exmap at = values;
            for (int i = 0; i < model.dof(); ++i) {
                at[model.coordinate(i).q] = q[i];
                at[model.coordinate(i).qd] = qd[i];
                at[model.coordinate(i).qdd] = qdd[i];
            }
            const VectorXd Q = numeric_generalized_forces(model, nm, q);
            const VectorXd expected = test::inverse_dynamics_full(nm, q, qd, qdd) - Q;
            const VectorXd gravity = test::gravity(nm, q) + test::spring_forces(nm, q);
            // Programs evaluated in order, numerically.
            auto run = [&](const Program& p) {
                GiNaC::exmap env = at;
                for (size_t t = 0; t < p.temps.size(); ++t) env[p.temps[t]] = test::evaluate(p.definitions[t], env);
                std::vector<double> out;
                for (const auto& o : p.outputs) out.push_back(test::evaluate(o, env));
                return out;
            };
            const std::vector<double> id_out = run(id), g_out = run(g);
            const VectorXd tau_lagrange = lagrange_values(q, qd, qdd).tau, tau_ne = ne_values(q, qd, qdd).tau;
            for (int i = 0; i < model.dof(); ++i) {
                const double tol = 1e-6 * (1 + expected.norm());
                EXPECT_NEAR(tau_lagrange[i], expected[i], tol) << "Lagrange tau" << i + 1;
                EXPECT_NEAR(tau_ne[i], expected[i], tol) << "Newton-Euler tau" << i + 1;
                EXPECT_NEAR(id_out[static_cast<size_t>(i)], expected[i], tol) << plan.inverse_dynamics.best().formulation;
                EXPECT_NEAR(g_out[static_cast<size_t>(i)], gravity[i], tol) << plan.gravity.best().formulation;
            }
        }
    }
}

TEST(GeneralizedForces, OutputsShowQ) {
    const auto summary = test::run_command(test::eomgen_binary() + " derive '" + loads_file("two_link_tip_force.yaml") + "'", false);
    EXPECT_NE(summary.output.find("tau = M(q)*qddot + H(q, qdot) + G(q) - Q(q)"), std::string::npos) << summary.output;
    EXPECT_NE(summary.output.find("\nQ2 = L2*Fn + L2*Fy*C12 - L2*Fx*S12\n"), std::string::npos) << summary.output;
    const auto json = test::run_command(test::eomgen_binary() + " derive -q '" + loads_file("two_link_tip_force.yaml") + "' --json -", false);
    EXPECT_NE(json.output.find("\"Q\": ["), std::string::npos) << json.output;
    const auto tex = test::run_command(test::eomgen_binary() + " derive -q '" + loads_file("two_link_tip_force.yaml") + "' --latex -", false);
    EXPECT_NE(tex.output.find("generalized forces by virtual work"), std::string::npos);
    EXPECT_NE(tex.output.find("\\delta W = \\sum_k"), std::string::npos);
    EXPECT_NE(tex.output.find("Q_{2} &="), std::string::npos) << tex.output;
}

TEST(GeneralizedForces, BadLoadsAreLocatedErrors) {
    const std::string head =
        "name: m\nparameters: {F: 1}\nlinks:\n  - {name: a, joint: {name: q1}, mass: 1, com: [0.5, 0, 0]}\n";
    struct Case {
        std::string loads, message;
    };
    for (const Case& c : std::vector<Case>{
             {"loads:\n  - {link: b, force: [F, 0, 0]}\n", "load on link 'b', which does not exist"},
             {"loads:\n  - {link: a}\n", "needs a 'force', a 'torque' or both"},
             {"loads:\n  - {link: a, torque: [0, 0, 1], at: [1, 0, 0]}\n", "'at' is the point of a force"},
             {"loads:\n  - {link: a, force: [F, 0, 0], axes: tool}\n", "axes must be 'base' or 'link'"},
             {"loads:\n  - {link: a, force: [G, 0, 0]}\n", "unknown name 'G'"},
             {"loads:\n  - {link: a, force: [F, 0, 0], frame: link}\n", "unknown key 'frame'"}}) {
        SCOPED_TRACE(c.loads);
        try {
            parse_model(head + c.loads, "m.yaml");
            ADD_FAILURE() << "accepted";
        } catch (const ModelError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(c.message), std::string::npos) << what;
            EXPECT_EQ(what.rfind("m.yaml:6:", 0), 0u) << what;
        }
    }
}

}  // namespace
}  // namespace eomgen
