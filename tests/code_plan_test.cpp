// The code-generation plan (src/planning/code_plan.hpp): every candidate of every
// function computes what the function's name promises, checked at random states
// against the independent numeric Newton–Euler (support/numeric_rne.hpp); the plan
// chooses the cheapest; which derivation the caller holds does not change it; baked
// parameters are gone from the planned model.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <regex>
#include <tuple>

#include "dynamics/christoffel.hpp"
#include "dynamics/composite_rigid_body.hpp"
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

// The quantities that the generated code names (w2_x, Ic3_xy, ...: newton_euler.cpp,
// composite_rigid_body.cpp), recomputed from forward kinematics and the link
// Jacobians of the independent reference (support/numeric_rne.hpp), time
// derivatives by central differences along q(t) = q + qd t + qdd t²/2.
class NamedQuantities {
public:
    NamedQuantities(const Model& m, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd, bool gravity = true)
        : nm_(m), q_(q), qd_(qd), qdd_(qdd) {
        if (!gravity) nm_.gravity.setZero();
        const size_t L = nm_.links.size();
        const auto x = test::forward_kinematics(nm_, q);
        std::vector<Eigen::Vector3d> w(L), wd(L), cdd(L), odd(L);
        const double h = 1e-5;
        for (size_t l = 0; l < L; ++l) {
            const auto at = [&](double t) { return velocities(static_cast<int>(l), t); };
            const auto [w0, vc0, vo0] = at(0);
            const auto [wp, vcp, vop] = at(h);
            const auto [wm, vcm, vom] = at(-h);
            (void)vc0;
            (void)vo0;
            w[l] = w0;
            wd[l] = (wp - wm) / (2 * h);
            cdd[l] = (vcp - vcm) / (2 * h) - nm_.gravity;  // gravity as the base's acceleration
            odd[l] = (vop - vom) / (2 * h) - nm_.gravity;
        }
        links_.resize(L);
        for (size_t l = 0; l < L; ++l) {
            const test::NumericLink& k = nm_.links[l];
            const Eigen::Matrix3d Rt = x[l].R.transpose();
            Link& out = links_[l];
            out.v["w"] = Rt * w[l];
            out.v["wd"] = Rt * wd[l];
            out.v["a"] = Rt * odd[l];
            out.v["ac"] = Rt * cdd[l];
            out.v["F"] = k.mass * out.v["ac"];
            out.v["N"] = k.inertia * out.v["wd"] + out.v["w"].cross(k.inertia * out.v["w"]);
            // The parent's force and moment (about the link frame's origin) on the link:
            // the rates of momentum of the links from it outwards, less their weights.
            Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
            for (size_t j = 0; j < L; ++j) {
                if (!outward_of(j, l)) continue;
                const test::NumericLink& b = nm_.links[j];
                const Eigen::Vector3d force = b.mass * cdd[j];
                const Eigen::Matrix3d Rj = x[j].R;
                const Eigen::Vector3d wj = Rj.transpose() * w[j], wdj = Rj.transpose() * wd[j];
                f += force;
                n += Rj * (b.inertia * wdj + wj.cross(b.inertia * wj)) + (x[j].com - x[l].origin).cross(force);
            }
            out.v["f"] = Rt * f;
            out.v["n"] = Rt * n;
            // Inertia about the link frame's origin, link axes: the link's own, and the
            // composite body's.
            out.m = k.mass;
            out.h = k.mass * k.com;
            out.I = k.inertia + k.mass * (k.com.squaredNorm() * Eigen::Matrix3d::Identity() - k.com * k.com.transpose());
            out.mc = 0;
            out.hc.setZero();
            out.Ic.setZero();
            for (size_t j = 0; j < L; ++j) {
                if (!outward_of(j, l)) continue;
                const test::NumericLink& b = nm_.links[j];
                const Eigen::Vector3d d = Rt * (x[j].com - x[l].origin);
                const Eigen::Matrix3d R = Rt * x[j].R;
                out.mc += b.mass;
                out.hc += b.mass * d;
                out.Ic += R * b.inertia * R.transpose() +
                          b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
            }
        }
    }

    // The value that `name` promises, if it is one of the names above.
    std::optional<double> operator()(const std::string& name) const {
        static const std::regex vector_name("(neg_)?(w|wd|a|ac|F|N|f|n)([0-9]+)_([xyz])");
        static const std::regex inertia_name("(neg_)?(m|h|I)(c?)([0-9]+)(_([xyz]+))?");
        std::smatch s;
        if (std::regex_match(name, s, vector_name)) {
            const Link& l = links_.at(std::stoul(s[3]) - 1);
            const double v = l.v.at(s[2])[s[4].str()[0] - 'x'];
            return s[1].matched ? -v : v;
        }
        if (std::regex_match(name, s, inertia_name)) {
            const Link& l = links_.at(std::stoul(s[4]) - 1);
            const bool composite = s[3].length() > 0;
            const std::string kind = s[2], axes = s[6];
            double v;
            if (kind == "m" && axes.empty()) v = composite ? l.mc : l.m;
            else if (kind == "h" && axes.size() == 1) v = (composite ? l.hc : l.h)[axes[0] - 'x'];
            else if (kind == "I" && axes.size() == 2) v = (composite ? l.Ic : l.I)(axes[0] - 'x', axes[1] - 'x');
            else return std::nullopt;
            return s[1].matched ? -v : v;
        }
        return std::nullopt;
    }

private:
    struct Link {
        std::map<std::string, Eigen::Vector3d> v;
        double m = 0, mc = 0;
        Eigen::Vector3d h, hc;
        Eigen::Matrix3d I, Ic;
    };

    // Whether link j is link l or outward of it.
    bool outward_of(size_t j, size_t l) const {
        for (int k = static_cast<int>(j); k >= 0; k = nm_.links[static_cast<size_t>(k)].parent)
            if (static_cast<size_t>(k) == l) return true;
        return false;
    }

    // ω, the centre of mass's and the frame origin's velocities (world) at time t.
    std::tuple<Eigen::Vector3d, Eigen::Vector3d, Eigen::Vector3d> velocities(int link, double t) const {
        const VectorXd q = q_ + qd_ * t + qdd_ * (t * t / 2), qd = qd_ + qdd_ * t;
        const VectorXd vw = test::com_jacobian(nm_, q, link) * qd;
        const auto x = test::forward_kinematics(nm_, q);
        const Eigen::Vector3d w = vw.tail<3>(), vc = vw.head<3>();
        return {w, vc, vc - w.cross(x[static_cast<size_t>(link)].com - x[static_cast<size_t>(link)].origin)};
    }

    test::NumericModel nm_;
    VectorXd q_, qd_, qdd_;
    std::vector<Link> links_;
};

// Every temporary of `p` (a program of the plan) whose name promises a quantity of
// the recursion holds that quantity, at random states; ∂X/∂q_k (dX_dq_k, the
// Christoffel symbols' program) too, by central differences in q_k. Returns how
// many names were checked.
// The state a program computes at: the full one (inverse dynamics), q̈ = 0 without
// gravity (H), or q̇ = q̈ = 0 (G).
enum class At { Full, RestNoGravity, Standstill };

size_t check_named_temporaries(const Model& m, const Program& p, unsigned seed, At state = At::Full) {
    const int n = m.dof();
    std::mt19937 rng(seed);
    size_t checked = 0;
    for (int trial = 0; trial < 3; ++trial) {
        const VectorXd q = test::random_vector(rng, n, 1.5);
        VectorXd qd = test::random_vector(rng, n, 1.0), qdd = test::random_vector(rng, n, 2.0);
        if (state != At::Full) qdd.setZero();
        if (state == At::Standstill) qd.setZero();
        const bool gravity = state != At::RestNoGravity;
        GiNaC::exmap at = test::parameter_values(m);
        for (int i = 0; i < n; ++i) {
            at[m.q()[i]] = q[i];
            at[m.qd()[i]] = qd[i];
            at[m.qdd()[i]] = qdd[i];
        }
        const NamedQuantities here(m, q, qd, qdd, gravity);
        checked = 0;
        for (size_t i = 0; i < p.temps.size(); ++i) {
            const GiNaC::ex value = GiNaC::evalf(p.definitions[i].subs(at));
            if (!GiNaC::is_a<GiNaC::numeric>(value)) {
                ADD_FAILURE() << p.temps[i] << " is not a number: " << value;
                return 0;
            }
            at[p.temps[i]] = value;
            const std::string name = p.temps[i].get_name();
            const double v = GiNaC::ex_to<GiNaC::numeric>(value).to_double();
            std::optional<double> expected = here(name);
            for (int k = 0; k < n && !expected; ++k) {
                const std::string suffix = "_d" + m.coordinate(k).name;
                if (name.size() <= suffix.size() + 1 || name[0] != 'd' ||
                    name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
                    continue;
                const std::string base = name.substr(1, name.size() - 1 - suffix.size());
                const double h = 1e-6;
                VectorXd up = q, down = q;
                up[k] += h;
                down[k] -= h;
                const auto above = NamedQuantities(m, up, qd, qdd, gravity)(base),
                           below = NamedQuantities(m, down, qd, qdd, gravity)(base);
                if (above && below) expected = (*above - *below) / (2 * h);
            }
            if (!expected) continue;
            EXPECT_LE(std::abs(v - *expected), 1e-6 * (1 + std::abs(*expected))) << name << " at trial " << trial;
            ++checked;
        }
    }
    return checked;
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
                } else if (f == &plan.inverse_dynamics_derivatives) {
                    // Central differences of the numeric Newton-Euler, by q then qd, by columns.
                    ASSERT_EQ(v.size(), static_cast<size_t>(2 * n * n));
                    for (int k = 0; k < 2 * n; ++k) {
                        VectorXd q_up = q, q_down = q, qd_up = qd, qd_down = qd;
                        (k < n ? q_up[k] : qd_up[k - n]) += eps;
                        (k < n ? q_down[k] : qd_down[k - n]) -= eps;
                        const VectorXd expected = (test::inverse_dynamics_full(nm, q_up, qd_up, qdd) -
                                                   test::inverse_dynamics_full(nm, q_down, qd_down, qdd)) /
                                                  (2 * eps);
                        ASSERT_TRUE(test::close(vector_of(v, n, static_cast<size_t>(k * n)), expected, 1e-6))
                            << "column " << k;
                    }
                } else {
                    ASSERT_EQ(f, &plan.potential_energy);
                    GiNaC::exmap at = test::parameter_values(m);
                    for (int i = 0; i < n; ++i) at[m.q()[i]] = q[i];
                    ASSERT_LE(test::rel_err(v[0], test::evaluate(plan.lagrange.V, at, "V")), 1e-12);
                }
            }
    }
}

TEST(CodePlan, EveryCandidateOfTheTwoLinkArmComputesItsFunction) {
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

TEST(CodePlan, LargeModelsUseTheRecursionsOnly) {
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
    // The dynamics part of the header (the kinematics functions after it compute their
    // own sines and cosines, frame by frame).
    const std::string full_header = emit_cpp(plan).text;
    const std::string header = full_header.substr(0, full_header.find("/// Number of links in the model file"));
    ASSERT_LT(header.size(), full_header.size());
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = header.find(what); at != std::string::npos; at = header.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("M(0, 0) = "), 1u);
    EXPECT_EQ(count("detail::mass_matrix<Scalar>(q, p, sin_q2, cos_q2,"), 3u);  // mass_matrix, forward, T
    // Once in each function with a program of its own (mass_matrix, bias, gravity,
    // coriolis, inverse_dynamics, detail::forward_dynamics_terms, kinetic_energy,
    // potential_energy, inverse_dynamics_derivatives), never in detail::mass_matrix;
    // mostly together with the next joint's (detail::sincos_pair).
    EXPECT_EQ(count("detail::sincos<Scalar>(q2, sin_q2, cos_q2);") + count("detail::sincos_pair<Scalar>(q2, ") +
                  count(", q2, sin_q3, cos_q3, sin_q2, cos_q2);"),
              9u);
    EXPECT_EQ(count("detail::sincos_pair<Scalar>(q2, q3, sin_q2, cos_q2, sin_q3, cos_q3);"), 8u);

    // The recursions' temporaries are named by link and quantity, under a comment per
    // link, and hold what their names say.
    // H, G, tau, forward, dtau
    EXPECT_EQ(count("    // link 'link3': velocities and accelerations\n"), 5u);
    EXPECT_EQ(count("    // link 'link3': force and moment from its parent\n"), 5u);
    EXPECT_EQ(count("    // link 'link3': composite body\n"), 2u);  // detail::mass_matrix, coriolis
    EXPECT_EQ(count("    Scalar sin_q2, cos_q2, sin_q3, cos_q3;\n"
                    "    detail::sincos_pair<Scalar>(q2, q3, sin_q2, cos_q2, sin_q3, cos_q3);\n"),
              8u);
    const size_t nl = m.links.size();
    EXPECT_GE(check_named_temporaries(m, plan.inverse_dynamics.best().program, 4), 15 * nl);
    EXPECT_GE(check_named_temporaries(m, plan.bias.best().program, 5, At::RestNoGravity), 10 * nl);
    EXPECT_GE(check_named_temporaries(m, plan.gravity.best().program, 5, At::Standstill), 3 * nl);
    EXPECT_GE(check_named_temporaries(m, complete_program(plan, plan.mass_matrix, plan.mass_matrix.best()), 6), 6 * nl);
    EXPECT_GE(check_named_temporaries(m, plan.coriolis.best().program, 7), 20 * nl);
}

TEST(CodePlan, NamedTemporariesOfTreesAndCadChains) {
    struct Case {
        std::string name;
        Model model;
    };
    std::vector<Case> cases;
    cases.push_back({"tree", parse_model(test::random_tree_yaml(11, 5), "random_tree_11_5.yaml")});
    cases.push_back({"cad chain", parse_model(test::random_cad_chain_yaml(4, 6), "cad_chain_4_6.yaml")});
    cases.push_back({"torso", load_model(test::model_path("torso_two_arms.yaml"))});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        NewtonEulerOptions with_gravity;
        const Program tau = prepare_for_code(newton_euler_tau_program(m, with_gravity), "x");
        const Program M = prepare_for_code(composite_rigid_body_mass_matrix(m), "x");
        EXPECT_GE(check_named_temporaries(m, tau, 8), 3 * m.links.size());
        EXPECT_GE(check_named_temporaries(m, M, 9), m.links.size());
        for (const Program* p : {&tau, &M}) {
            // Every temporary of the recursions is in a section, the sections in
            // recursion order (each link's once), the others numbered.
            std::vector<std::string> sections;
            for (const auto& t : p->temps) {
                const TempNote* note = p->note(t);
                ASSERT_NE(note, nullptr) << t;
                if (sections.empty() || sections.back() != note->section) sections.push_back(note->section);
            }
            std::set<std::string> distinct(sections.begin(), sections.end());
            EXPECT_EQ(distinct.size(), sections.size()) << "a section comes back";
        }
    }
}

TEST(CodePlan, CadPrecisionChainWithBakedParameters) {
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

TEST(CodePlan, TheDerivationTheCallerHoldsDoesNotChangeTheCode) {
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

TEST(Christoffel, ProgramFormAgreesWithTheClosedForm) {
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
