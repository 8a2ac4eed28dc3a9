// The code-generation plan (src/planning/code_plan.hpp): every candidate of every
// function computes what the function's name promises, checked at random states
// against the independent numeric Newton–Euler (support/numeric_rne.hpp); the plan
// chooses the cheapest; which derivation the caller holds does not change it; baked
// parameters are gone from the planned model.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/christoffel.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "emitters/cpp_emitter.hpp"
#include "model/model_loader.hpp"
#include "planning/code_plan.hpp"
#include "simplification/evaluator.hpp"
#include "simplification/program_transforms.hpp"
#include "support/compare.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"
#include "support/test_paths.hpp"

namespace eomgen {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Evaluates a candidate's program at (q, qd, qdd) with the model's default parameters.
class ProgramValue {
public:
    ProgramValue(const Model& m, const Program& p) : n_(m.dof()) {
        std::vector<GiNaC::symbol> inputs;
        for (const auto& s : m.q()) inputs.push_back(s);
        for (const auto& s : m.qd()) inputs.push_back(s);
        for (const auto& s : m.qdd()) inputs.push_back(s);
        evaluator_ = std::make_unique<Evaluator>(inline_program(p), inputs, m.default_values());
    }
    std::vector<double> operator()(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) const {
        std::vector<double> x(q.data(), q.data() + n_);
        x.insert(x.end(), qd.data(), qd.data() + n_);
        x.insert(x.end(), qdd.data(), qdd.data() + n_);
        return (*evaluator_)(x);
    }

private:
    int n_;
    std::unique_ptr<Evaluator> evaluator_;
};

MatrixXd lower_to_matrix(const std::vector<double>& v, int n, size_t first = 0) {
    MatrixXd M(n, n);
    size_t k = first;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) M(i, j) = M(j, i) = v[k++];
    return M;
}

VectorXd vector_of(const std::vector<double>& v, int n, size_t first = 0) {
    VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = v[first + static_cast<size_t>(i)];
    return x;
}

// Every candidate of every function against the numeric reference, and the choice.
void check_plan(const CodePlan& plan, unsigned seed) {
    const Model& m = plan.model;
    const int n = m.dof();
    const test::NumericModel nm(m);
    for (const FunctionPlan* f : plan.functions()) {
        SCOPED_TRACE(f->function);
        ASSERT_FALSE(f->candidates.empty());
        for (size_t i = 0; i < f->candidates.size(); ++i) {
            // What the function runs: its own program and the shared M's body.
            OperationCount ops = count_operations(f->candidates[i].program);
            if (f->candidates[i].calls_mass_matrix) ops += count_operations(plan.shared_mass_matrix->body);
            EXPECT_EQ(f->candidates[i].operations.multiplications, ops.multiplications);
            EXPECT_EQ(f->candidates[i].operations.additions, ops.additions);
            EXPECT_EQ(f->candidates[i].operations.calls, ops.calls);
            EXPECT_LE(total_operations(f->best().operations), total_operations(f->candidates[i].operations));
            if (i < f->chosen) {  // the first of equals is chosen
                EXPECT_LT(total_operations(f->best().operations), total_operations(f->candidates[i].operations));
            }
        }
    }
    std::vector<std::vector<ProgramValue>> values;  // per function, per candidate
    for (const FunctionPlan* f : plan.functions()) {
        values.emplace_back();
        for (const Candidate& c : f->candidates) values.back().emplace_back(m, complete_program(plan, *f, c));
    }
    std::mt19937 rng(seed);
    for (int k = 0; k < 20; ++k) {
        const VectorXd q = test::random_vector(rng, n, 1.5), qd = test::random_vector(rng, n, 1.0),
                       qdd = test::random_vector(rng, n, 2.0);
        const MatrixXd M = test::mass_matrix(nm, q);
        const VectorXd h = test::inverse_dynamics_full(nm, q, qd, VectorXd::Zero(n));
        const VectorXd H = test::bias(nm, q, qd);
        const VectorXd G = test::inverse_dynamics_full(nm, q, VectorXd::Zero(n), VectorXd::Zero(n));
        const VectorXd tau = test::inverse_dynamics_full(nm, q, qd, qdd);
        const double T = test::kinetic_energy(nm, q, qd);
        // Ṁ by central differences along qd, for the skew-symmetry of Ṁ − 2C.
        const double eps = 1e-6;
        const MatrixXd Mdot = (test::mass_matrix(nm, q + eps * qd) - test::mass_matrix(nm, q - eps * qd)) / (2 * eps);
        for (size_t fi = 0; fi < plan.functions().size(); ++fi)
            for (size_t ci = 0; ci < plan.functions()[fi]->candidates.size(); ++ci) {
                const FunctionPlan* f = plan.functions()[fi];
                SCOPED_TRACE(f->function + " by " + f->candidates[ci].formulation);
                const std::vector<double> v = values[fi][ci](q, qd, qdd);
                if (f == &plan.mass_matrix) {
                    ASSERT_TRUE(test::close(lower_to_matrix(v, n), M, 1e-9));
                } else if (f == &plan.bias) {
                    ASSERT_TRUE(test::close(vector_of(v, n), H, 1e-9));
                } else if (f == &plan.gravity) {
                    ASSERT_TRUE(test::close(vector_of(v, n), G, 1e-9));
                } else if (f == &plan.coriolis) {
                    MatrixXd C(n, n);
                    for (int i = 0; i < n; ++i)
                        for (int j = 0; j < n; ++j) C(i, j) = v[static_cast<size_t>(i * n + j)];
                    ASSERT_TRUE(test::close(C * qd, H, 1e-9));
                    const MatrixXd S = Mdot - 2 * C;
                    ASSERT_TRUE(test::close(S + S.transpose(), MatrixXd::Zero(n, n), 1e-6));
                } else if (f == &plan.inverse_dynamics) {
                    ASSERT_TRUE(test::close(vector_of(v, n), tau, 1e-9));
                } else if (f == &plan.forward_dynamics) {
                    ASSERT_TRUE(test::close(lower_to_matrix(v, n), M, 1e-9));
                    ASSERT_TRUE(test::close(vector_of(v, n, static_cast<size_t>(n * (n + 1) / 2)), h, 1e-9));
                } else if (f == &plan.kinetic_energy) {
                    ASSERT_LE(test::rel_err(v[0], T), 1e-9);
                } else {
                    ASSERT_EQ(f, &plan.potential_energy);
                    GiNaC::exmap at = test::parameter_values(m);
                    for (int i = 0; i < n; ++i) at[m.q()[i]] = q[i];
                    ASSERT_LE(test::rel_err(v[0], test::evaluate(plan.lagrange.V, at, "V")), 1e-12);
                }
            }
    }
}

TEST(code_plan, EveryCandidateOfTheTwoLinkArmComputesItsFunction) {
    const Model m = load_model(test::model_path("two_link_planar.yaml"));
    const CodePlan plan = plan_code(m, derive_lagrange(m));
    ASSERT_TRUE(plan.lagrange.simplified);
    // Small and in closed form: Lagrange competes with every recursion.
    EXPECT_EQ(plan.mass_matrix.candidates.size(), 2u);
    EXPECT_EQ(plan.mass_matrix.candidates[0].formulation.rfind("Lagrange closed form", 0), 0u);
    EXPECT_EQ(plan.coriolis.candidates[1].formulation, "Christoffel symbols of the composite-rigid-body M");
    EXPECT_EQ(plan.potential_energy.candidates.size(), 1u);
    check_plan(plan, 1);
}

TEST(code_plan, LargeModelsUseTheRecursionsOnly) {
    const Model m = load_model(test::model_path("puma560.yaml"));
    const CodePlan plan = plan_code(m, derive_lagrange(m));
    ASSERT_FALSE(plan.lagrange.simplified);
    for (const FunctionPlan* f : {&plan.mass_matrix, &plan.bias, &plan.gravity, &plan.coriolis,
                                  &plan.inverse_dynamics, &plan.forward_dynamics})
        EXPECT_EQ(f->candidates.size(), 1u) << f->function;
    EXPECT_EQ(plan.mass_matrix.best().formulation, "composite-rigid-body recursion (detail::mass_matrix)");
    EXPECT_EQ(plan.inverse_dynamics.best().formulation, "recursive Newton-Euler");
    EXPECT_EQ(plan.kinetic_energy.best().formulation,
              "1/2 qd' M qd, M by composite-rigid-body recursion (detail::mass_matrix)");
    check_plan(plan, 2);

    // One M program, run by three functions; each sine and cosine computed once in each.
    ASSERT_TRUE(plan.emits_shared_mass_matrix());
    EXPECT_TRUE(plan.mass_matrix.best().calls_mass_matrix);
    EXPECT_TRUE(plan.forward_dynamics.best().calls_mass_matrix);
    EXPECT_TRUE(plan.kinetic_energy.best().calls_mass_matrix);
    EXPECT_EQ(plan.shared_mass_matrix->arguments.size(), 10u);  // sin and cos of q2 ... q6
    EXPECT_EQ(plan.shared_mass_matrix->arguments[0].get_name(), "sin_q2");
    EXPECT_EQ(plan.shared_mass_matrix->arguments[1].get_name(), "cos_q2");
    EXPECT_EQ(count_operations(plan.shared_mass_matrix->body).calls, 0);
    EXPECT_EQ(plan.forward_dynamics.best().operations.calls, 10);
    const std::string header = emit_cpp(plan).text;
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = header.find(what); at != std::string::npos; at = header.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("M(0, 0) = "), 1u);
    EXPECT_EQ(count("detail::mass_matrix(q, p, sin_q2, cos_q2,"), 3u);
    EXPECT_EQ(count("std::sin(q2)"), 8u);  // once in each of the eight functions, never in detail
}

TEST(code_plan, CadPrecisionChainWithBakedParameters) {
    const Model m =
        parse_model(test::random_cad_chain_yaml(7, 4, test::CadInertia::Symbolic), "cad_symbolic_chain_7_4.yaml");
    std::vector<std::string> all;
    for (const auto& p : m.parameters) all.push_back(p.name);
    ASSERT_GT(all.size(), 5u);
    {
        SCOPED_TRACE("runtime parameters");
        check_plan(plan_code(m, derive_lagrange(m)), 5);
    }
    CodeOptions options;
    options.bake = all;
    const CodePlan plan = plan_code(m, derive_lagrange(m), options);
    EXPECT_TRUE(plan.model.parameters.empty());
    EXPECT_EQ(plan.baked, all);
    check_plan(plan, 3);
}

TEST(code_plan, TheDerivationTheCallerHoldsDoesNotChangeTheCode) {
    for (const char* file : {"two_link_planar.yaml", "scara.yaml"}) {
        SCOPED_TRACE(file);
        const Model m = load_model(test::model_path(file));
        CodeOptions options;
        options.namespace_name = "eom::same";
        const std::string by_lagrange = emit_cpp(plan_code(m, derive_lagrange(m), options)).text;
        const std::string by_newton_euler = emit_cpp(plan_code(m, derive_newton_euler(m), options)).text;
        EXPECT_EQ(by_lagrange, by_newton_euler);
        EXPECT_NE(by_lagrange.find("namespace eom::same {"), std::string::npos);
    }
}

TEST(christoffel, ProgramFormAgreesWithTheClosedForm) {
    const Model m = load_model(test::model_path("three_link_planar.yaml"));
    const int n = m.dof();
    const Dynamics d = derive_lagrange(m, DeriveOptions{SimplifyMode::Always});
    std::vector<GiNaC::ex> M_lower, closed;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) M_lower.push_back(d.M[i][j]);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) closed.push_back(d.C[i][j]);
    const Program Mp = eliminate_common_subexpressions(M_lower, "_m");
    const Program both = christoffel_program(Mp, m.q(), m.qd());
    ASSERT_EQ(both.outputs.size(), static_cast<size_t>(n * n));
    Program reference;
    reference.outputs = closed;
    const ProgramValue from_programs(m, both), from_closed_forms(m, reference);
    std::mt19937 rng(4);
    for (int k = 0; k < 20; ++k) {
        const VectorXd q = test::random_vector(rng, n, 2.0), qd = test::random_vector(rng, n, 1.0);
        const std::vector<double> a = from_programs(q, qd, VectorXd::Zero(n)), b = from_closed_forms(q, qd, VectorXd::Zero(n));
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) ASSERT_LE(test::rel_err(a[i], b[i]), 1e-12) << "output " << i;
    }
}

}  // namespace
}  // namespace eomgen
