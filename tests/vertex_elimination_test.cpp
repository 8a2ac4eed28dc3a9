// jacobian_by_vertex_elimination (vertex_elimination.hpp): the Jacobian of a program
// in reverse mode. Checked against GiNaC's own derivative of the inlined outputs (a
// small program with shared temporaries, sines, a product of three factors and a
// sign), against forward mode (differentiate_program) and central differences of τ
// on the Newton–Euler programs of random CAD chains and trees, and, for the claim
// that makes it a candidate, on the operation counts of the KUKA iiwa 7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "dynamics/newton_euler.hpp"
#include "model/bake.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"
#include "simplification/program_derivative.hpp"
#include "simplification/program_transforms.hpp"
#include "simplification/vertex_elimination.hpp"
#include "support/program_values.hpp"
#include "support/random_chain.hpp"
#include "support/test_paths.hpp"
#include "support/compare.hpp"

namespace eomgen {
namespace {

using GiNaC::ex;
using GiNaC::symbol;

TEST(VertexElimination, EqualsGiNaCsDerivativeOfTheInlinedOutputs) {
    const symbol a("a"), b("b"), c("c"), x0("x0"), x1("x1"), x2("x2"), x3("x3");
    Program p;
    p.temps = {x0, x1, x2, x3};
    p.definitions = {sin(a) * b, x0 * x0 + cos(a), x1 * b * x0 + GiNaC::csgn(b) * c, 2 * c * c};
    p.outputs = {x2, x1 - x0, 3, x3 + x0};
    const std::vector<symbol> variables{a, b};
    const Program j = jacobian_by_vertex_elimination(p, variables, "_v");
    ASSERT_EQ(j.outputs.size(), variables.size() * p.outputs.size());
    const std::vector<ex> inlined = inline_program(p);
    const std::vector<ex> derivatives = inline_program(j);
    for (size_t k = 0; k < variables.size(); ++k)
        for (size_t o = 0; o < p.outputs.size(); ++o) {
            const ex expected = without_sign_derivatives(inlined[o].diff(variables[k]));
            const ex got = derivatives[k * p.outputs.size() + o];
            EXPECT_TRUE((got - expected).expand().is_zero())
                << "d output " << o << " / d " << variables[k] << ": " << got << " against " << expected;
        }
    // c is no variable: x3 (2 c^2) is a constant, and the constant output's row is 0.
    EXPECT_TRUE(derivatives[2].is_zero());
    EXPECT_TRUE(derivatives[p.outputs.size() + 2].is_zero());
}

// Nothing depends on a variable (a chain whose torques are constant): all zero.
TEST(VertexElimination, ConstantProgramHasZeroJacobian) {
    const symbol a("a"), c("c"), x0("x0");
    Program p;
    p.temps = {x0};
    p.definitions = {c * c + 1};
    p.outputs = {x0, 2 * c};
    const Program j = jacobian_by_vertex_elimination(p, {a}, "_v");
    ASSERT_EQ(j.outputs.size(), 2u);
    for (const ex& d : j.outputs) EXPECT_TRUE(d.is_zero()) << d;
}

// Random values for every free symbol of `p` (the coordinates and any parameter).
GiNaC::exmap random_point(const Program& p, std::mt19937& engine) {
    std::set<ex, GiNaC::ex_is_less> temps(p.temps.begin(), p.temps.end()), free;
    auto collect = [&](const ex& e) {
        for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
            if (GiNaC::is_a<symbol>(*it) && !temps.count(*it)) free.insert(*it);
    };
    for (const auto& d : p.definitions) collect(d);
    for (const auto& o : p.outputs) collect(o);
    GiNaC::exmap point;
    for (const auto& s : free) point[s] = test::uniform(engine, -1.5, 1.5);
    return point;
}

// q, then q̇: the variables of ∂τ/∂(q, q̇), in the order the code plan uses.
std::vector<symbol> coordinates_and_velocities(const Model& model) {
    std::vector<symbol> q_qd = model.q();
    for (const auto& v : model.qd()) q_qd.push_back(v);
    return q_qd;
}

double largest(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = eomgen::test::worst_of(m, std::abs(x));
    return m;
}

void expect_same_as_forward_mode(const Model& model, const std::string& what) {
    const Program tau = prepare_for_code(newton_euler_tau_program(model), "x");
    const std::vector<symbol> q_qd = coordinates_and_velocities(model);
    const Program reverse = jacobian_by_vertex_elimination(tau, q_qd, "_v");
    const Program forward = differentiate_program(tau, q_qd, "_d");
    std::mt19937 engine(17);
    for (int trial = 0; trial < 3; ++trial) {
        const GiNaC::exmap point = random_point(tau, engine);
        const std::vector<double> r = test::program_values(reverse, point);
        const std::vector<double> f = test::program_values(forward, point);
        ASSERT_EQ(r.size(), f.size());
        const double scale = std::max(1.0, largest(f));
        for (size_t i = 0; i < r.size(); ++i)
            EXPECT_NEAR(r[i], f[i], 1e-10 * scale) << what << ", entry " << i << " (variable "
                                                  << q_qd[i / tau.outputs.size()] << ", torque "
                                                  << i % tau.outputs.size() + 1 << ")";
    }
}

TEST(VertexElimination, AgreesWithForwardModeOnCadChains) {
    for (unsigned seed : {3u, 11u})
        expect_same_as_forward_mode(parse_model(test::random_cad_chain_yaml(seed, 6), "cad.yaml"),
                                    "CAD chain " + std::to_string(seed));
    expect_same_as_forward_mode(
        parse_model(test::random_cad_chain_yaml(5, 4, test::CadInertia::Symbolic), "cad_symbolic.yaml"),
        "CAD chain 5, symbolic inertia");
}

TEST(VertexElimination, AgreesWithForwardModeOnTreesAndRandomChains) {
    expect_same_as_forward_mode(parse_model(test::random_tree_yaml(7, 5), "tree.yaml"), "random tree 7");
    expect_same_as_forward_mode(parse_model(test::random_chain_yaml(9, 5), "chain.yaml"), "random chain 9");
}

TEST(VertexElimination, AgreesWithCentralDifferencesOfTau) {
    const Model model = parse_model(test::random_cad_chain_yaml(21, 5), "cad.yaml");
    const Program tau = prepare_for_code(newton_euler_tau_program(model), "x");
    const std::vector<symbol> q_qd = coordinates_and_velocities(model);
    const Program jacobian = jacobian_by_vertex_elimination(tau, q_qd, "_v");
    std::mt19937 engine(5);
    const GiNaC::exmap point = random_point(tau, engine);
    const std::vector<double> analytic = test::program_values(jacobian, point);
    const size_t n = tau.outputs.size();
    const double h = 1e-6;
    for (size_t k = 0; k < q_qd.size(); ++k) {
        GiNaC::exmap plus = point, minus = point;
        const double x = GiNaC::ex_to<GiNaC::numeric>(point.at(q_qd[k])).to_double();
        plus[q_qd[k]] = x + h;
        minus[q_qd[k]] = x - h;
        const std::vector<double> up = test::program_values(tau, plus), down = test::program_values(tau, minus);
        for (size_t o = 0; o < n; ++o) {
            const double difference = (up[o] - down[o]) / (2 * h);
            EXPECT_NEAR(analytic[k * n + o], difference, 1e-6 * std::max(1.0, std::abs(difference)))
                << "d tau" << o + 1 << " / d " << q_qd[k];
        }
    }
}

// Reverse mode is a candidate because it is the cheaper for a 7-joint arm: at
// most 92% of forward mode's operations for the iiwa with its geometry baked (4,688
// against 5,180 when this was written).
TEST(VertexElimination, CheaperThanForwardModeForTheIiwa) {
    const Model loaded = load_model(test::model_path("kuka_iiwa7.yaml"));
    const Model model = bake_parameters(loaded, resolve_bake_names(loaded, {"non-inertial"}));
    const Program tau = prepare_for_code(newton_euler_tau_program(model), "x");
    const std::vector<symbol> q_qd = coordinates_and_velocities(model);
    const long reverse =
        total_operations(count_operations(prepare_for_code(jacobian_by_vertex_elimination(tau, q_qd, "_v"), "y")));
    const long forward = total_operations(count_operations(prepare_for_code(differentiate_program(tau, q_qd, "_d"), "y")));
    EXPECT_LT(reverse, 0.92 * forward) << "reverse " << reverse << ", forward " << forward;
}

}  // namespace
}  // namespace eomgen
