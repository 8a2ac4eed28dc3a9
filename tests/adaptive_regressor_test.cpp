// The adaptive-control form of the regressor (src/dynamics/adaptive_regressor.cpp),
// Y_r(q, q̇, q̇_r, q̈_r) π = M q̈_r + C q̇_r + G + D(q̇), against independent references
// on every shipped model, seeded random chains and trees and CAD-style chains:
//  - M, C, G, D of the Lagrange derivation (C its Christoffel matrix), and C again
//    from Christoffel symbols of central differences of the Lagrange M (no code of
//    christoffel.cpp involved);
//  - with q̇_r = q̇ and q̈_r = q̈, Y_r = Y (numerically everywhere, exactly on small models);
//  - the C implied by Y_r makes Ṁ − 2C skew-symmetric (Ṁ by central differences of
//    the M implied by Y_r along q̇), for random π;
//  - the base form: Y_r,base π_base = Y_r π for random standard parameters π (so the
//    dependent columns of Y_r are the same combinations as Y's), and the numeric rank
//    of Y_r stacked over random states is the number of base parameters.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dynamics/adaptive_regressor.hpp"
#include "dynamics/base_parameters.hpp"
#include "dynamics/lagrange.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"
#include "simplification/evaluator.hpp"
#include "support/compare.hpp"
#include "support/regressor_cases.hpp"
#include "support/run_command.hpp"
#include "support/state_inputs.hpp"
#include "support/test_paths.hpp"

namespace {

using eomgen::AdaptiveRegressor;
using eomgen::Model;
using eomgen::Regressor;
using eomgen::test::flatten;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using GiNaC::ex;

double uniform(std::mt19937& e, double lo, double hi) { return lo + (hi - lo) * (e() / 4294967296.0); }

// The inputs q, q̇, q̈, the parameters (inputs_of), then q̇_r and q̈_r; a state's values.
struct AdaptiveCase {
    const Model& m;
    int n;
    Regressor r;
    AdaptiveRegressor a;
    std::vector<GiNaC::symbol> symbols;
    std::vector<double> x;
    size_t ref;  // index of q̇_r,0 in x

    explicit AdaptiveCase(const Model& model) : m(model), n(model.dof()), r(eomgen::standard_regressor(model)),
                                         a(eomgen::adaptive_regressor(model, r)) {
        eomgen::test::Inputs in = eomgen::test::inputs_of(model);
        symbols = in.symbols;
        x = in.values;
        ref = x.size();
        symbols.insert(symbols.end(), a.qd_r.begin(), a.qd_r.end());
        symbols.insert(symbols.end(), a.qdd_r.begin(), a.qdd_r.end());
        x.resize(x.size() + 2 * n, 0.0);
    }
    // A random q, q̇, q̈ (random_state) and q̇_r in [-2, 2), q̈_r in [-3, 3).
    void random(std::mt19937& rng) {
        eomgen::test::random_state(m, rng, x);
        for (int i = 0; i < n; ++i) {
            x[ref + i] = uniform(rng, -2.0, 2.0);
            x[ref + n + i] = uniform(rng, -3.0, 3.0);
        }
    }
    double* q() { return x.data(); }
    double* qd() { return x.data() + n; }
    double* qdd() { return x.data() + 2 * n; }
    double* qd_r() { return x.data() + ref; }
    double* qdd_r() { return x.data() + ref + n; }
};

// Y π for the row-major values of Y (n × π.size()).
VectorXd times(const std::vector<double>& Y, const VectorXd& pi, int n) {
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(Y.data(), n,
                                                                                                  pi.size()) *
           pi;
}

VectorXd values(const eomgen::Evaluator& e, const std::vector<double>& x) {
    const std::vector<double> v = e(x);
    return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

MatrixXd square(const eomgen::Evaluator& e, const std::vector<double>& x, int n) {
    const std::vector<double> v = e(x);
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), n, n);
}

TEST(AdaptiveRegressor, YrTimesPiIsMTimesQddrPlusCTimesQdrPlusGPlusDOfLagrange) {
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        AdaptiveCase s(m);
        const int n = s.n;
        ASSERT_EQ(s.a.Y.size(), static_cast<size_t>(n));
        ASSERT_EQ(s.a.Y[0].size(), s.r.standard.size());
        eomgen::DeriveOptions options;
        options.simplify = eomgen::SimplifyMode::Never;
        const eomgen::Dynamics d = eomgen::derive_lagrange(m, options);
        const eomgen::Evaluator Yr(flatten(s.a.Y), s.symbols), pi(eomgen::standard_values(s.r), s.symbols);
        const eomgen::Evaluator M(flatten(d.M), s.symbols), C(flatten(d.C), s.symbols), G(d.G, s.symbols), D(d.D, s.symbols);
        std::mt19937 rng(11);
        double worst = 0, worst_fd = 0;
        for (int k = 0; k < 30; ++k) {
            s.random(rng);
            const VectorXd qd_r = Eigen::Map<const VectorXd>(s.qd_r(), n), qdd_r = Eigen::Map<const VectorXd>(s.qdd_r(), n);
            const VectorXd lhs = times(Yr(s.x), values(pi, s.x), n);
            const VectorXd GD = values(G, s.x) + values(D, s.x);
            const VectorXd rhs = square(M, s.x, n) * qdd_r + square(C, s.x, n) * qd_r + GD;
            worst = eomgen::test::worst_of(worst, eomgen::test::rel_err(lhs, rhs));
            if (k >= 5) continue;
            // C from the Christoffel symbols of central differences of the Lagrange M.
            const double h = 1e-5;
            std::vector<MatrixXd> dM(n);
            for (int j = 0; j < n; ++j) {
                std::vector<double> xp = s.x, xm = s.x;
                xp[j] += h;
                xm[j] -= h;
                dM[j] = (square(M, xp, n) - square(M, xm, n)) / (2 * h);
            }
            MatrixXd Cfd = MatrixXd::Zero(n, n);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (int l = 0; l < n; ++l)
                        Cfd(i, j) += 0.5 * (dM[l](i, j) + dM[j](i, l) - dM[i](j, l)) * s.qd()[l];
            const VectorXd rhs_fd = square(M, s.x, n) * qdd_r + Cfd * qd_r + GD;
            worst_fd = eomgen::test::worst_of(worst_fd, eomgen::test::rel_err(lhs, rhs_fd));
        }
        EXPECT_LE(worst, 1e-9);
        EXPECT_LE(worst_fd, 1e-6);
    }
}

TEST(AdaptiveRegressor, IsTheStandardRegressorWhereTheReferenceIsTheMotion) {
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        AdaptiveCase s(c.model);
        const int n = s.n;
        const eomgen::Evaluator Yr(flatten(s.a.Y), s.symbols), Y(flatten(s.r.Y), s.symbols);
        std::mt19937 rng(5);
        double worst = 0, differs = 0;
        for (int k = 0; k < 20; ++k) {
            s.random(rng);
            const std::vector<double> general = Yr(s.x);
            std::copy(s.qd(), s.qd() + n, s.qd_r());
            std::copy(s.qdd(), s.qdd() + n, s.qdd_r());
            const std::vector<double> yr = Yr(s.x), y = Y(s.x);
            for (size_t e = 0; e < y.size(); ++e) {
                worst = eomgen::test::worst_of(worst, eomgen::test::rel_err(yr[e], y[e]));
                differs = eomgen::test::worst_of(differs, std::abs(general[e] - y[e]));
            }
        }
        EXPECT_LE(worst, 1e-12);
        EXPECT_GT(differs, 1e-3);  // at other references Y_r is not Y
    }
}

// The two orders of projection (RegressorForm) give the same Y_r entry by entry, as
// plain expressions and as the straight-line programs the code is made from.
TEST(AdaptiveRegressor, CheckProjectedAxesAndProgramsEqualCarriedWrenchesEntryByEntry) {
    using eomgen::RegressorForm;
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        AdaptiveCase s(c.model);
        const AdaptiveRegressor projected = eomgen::adaptive_regressor(s.m, s.r, RegressorForm::ProjectedAxes, &s.a);
        ASSERT_EQ(projected.qd_r, s.a.qd_r);
        ASSERT_EQ(projected.qdd_r, s.a.qdd_r);
        const eomgen::Evaluator carried(flatten(s.a.Y), s.symbols), other(flatten(projected.Y), s.symbols);
        const eomgen::Evaluator pc(
            eomgen::inline_program(eomgen::adaptive_regressor_program(s.m, s.r, s.a, RegressorForm::CarriedWrenches)),
            s.symbols);
        const eomgen::Evaluator pp(
            eomgen::inline_program(eomgen::adaptive_regressor_program(s.m, s.r, s.a, RegressorForm::ProjectedAxes)),
            s.symbols);
        std::mt19937 rng(31);
        double worst = 0, largest = 0;
        for (int k = 0; k < 10; ++k) {
            s.random(rng);
            const std::vector<double> y = carried(s.x), yp = other(s.x), ypc = pc(s.x), ypp = pp(s.x);
            ASSERT_EQ(yp.size(), y.size());
            ASSERT_EQ(ypc.size(), y.size());
            ASSERT_EQ(ypp.size(), y.size());
            for (size_t e = 0; e < y.size(); ++e) {
                largest = eomgen::test::worst_of(largest, std::abs(y[e]));
                for (double v : {yp[e], ypc[e], ypp[e]})
                    worst = eomgen::test::worst_of(worst, eomgen::test::rel_err(v, y[e]));
            }
        }
        EXPECT_LE(worst, 1e-9);
        EXPECT_GT(largest, 0.0);  // the comparison is not of zeros only
    }
}

TEST(AdaptiveRegressor, ExamEqualsStandardRegressorExactlyOnSmallModels) {
    for (const std::string file : {"two_link_planar.yaml", "cart_spring_pendulum.yaml", "three_link_planar.yaml", "gripper.yaml"}) {
        SCOPED_TRACE(file);
        const Model m = eomgen::load_model(eomgen::test::model_path(file));
        const Regressor r = eomgen::standard_regressor(m);
        const AdaptiveRegressor a = eomgen::adaptive_regressor(m, r);
        GiNaC::exmap same;
        const auto qd = m.qd(), qdd = m.qdd();
        for (int i = 0; i < m.dof(); ++i) {
            same[a.qd_r[i]] = qd[i];
            same[a.qdd_r[i]] = qdd[i];
        }
        for (int i = 0; i < m.dof(); ++i)
            for (size_t col = 0; col < r.standard.size(); ++col)
                EXPECT_TRUE((a.Y[i][col].subs(same) - r.Y[i][col]).expand().is_zero())
                    << r.standard[col].name << " row " << i;
    }
}

TEST(AdaptiveRegressor, CheckImpliedCMakesMdotMinus2CSkewSymmetric) {
    int nontrivial = 0;
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        AdaptiveCase s(c.model);
        const int n = s.n;
        const eomgen::Evaluator Yr(flatten(s.a.Y), s.symbols);
        std::mt19937 rng(23);
        VectorXd pi(s.r.standard.size());  // any π: the property holds column by column
        for (Eigen::Index k = 0; k < pi.size(); ++k) pi[k] = uniform(rng, -1.0, 1.0);
        auto Y_pi = [&](const std::vector<double>& x) { return times(Yr(x), pi, n); };
        // M(q) from Y_r at q̇ = q̇_r = 0 (unit q̈_r), C(q, q̇) from unit q̇_r at q̈_r = 0.
        auto implied = [&](std::vector<double> x, bool coriolis) {
            std::fill(x.begin() + s.ref, x.end(), 0.0);
            if (!coriolis) std::fill(x.begin() + n, x.begin() + 3 * n, 0.0);
            const VectorXd base = Y_pi(x);
            MatrixXd out(n, n);
            for (int j = 0; j < n; ++j) {
                x[s.ref + (coriolis ? 0 : n) + j] = 1.0;
                out.col(j) = Y_pi(x) - base;
                x[s.ref + (coriolis ? 0 : n) + j] = 0.0;
            }
            return out;
        };
        double worst = 0, largest = 0;
        for (int k = 0; k < 6; ++k) {
            s.random(rng);
            const double h = 1e-5;
            std::vector<double> xp = s.x, xm = s.x;
            for (int i = 0; i < n; ++i) {
                xp[i] += h * s.qd()[i];
                xm[i] -= h * s.qd()[i];
            }
            const MatrixXd Mdot = (implied(xp, false) - implied(xm, false)) / (2 * h);
            const MatrixXd N = Mdot - 2 * implied(s.x, true);
            worst = eomgen::test::worst_of(worst, (N + N.transpose()).norm() / std::max(1.0, Mdot.norm()));
            largest = eomgen::test::worst_of(largest, N.norm());
        }
        EXPECT_LE(worst, 1e-6);
        if (largest > 1e-3) ++nontrivial;
    }
    EXPECT_GE(nontrivial, 20);  // Ṁ − 2C not trivially 0 (it is for a constant M)
}

// The rank of W with its columns scaled to unit norm (zero columns stay zero).
int column_scaled_rank(MatrixXd W) {
    for (Eigen::Index c = 0; c < W.cols(); ++c)
        if (W.col(c).norm() > 1e-12 * W.norm()) W.col(c) /= W.col(c).norm();
    Eigen::ColPivHouseholderQR<MatrixXd> qr(W);
    qr.setThreshold(1e-9);
    return static_cast<int>(qr.rank());
}

TEST(AdaptiveRegressor, CheckBaseFormForAnyParametersAndRank) {
    int derived = 0;
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        AdaptiveCase s(c.model);
        const int n = s.n;
        eomgen::BaseParameters b;
        try {
            b = eomgen::base_parameters(c.model, s.r);
        } catch (const eomgen::BaseParameterError&) {
            continue;  // floating-point geometry next to symbols (regressor_test checks the refusal)
        }
        ++derived;
        const eomgen::ExMatrix Yb = eomgen::adaptive_base_regressor(s.a, b);
        ASSERT_EQ(Yb.size(), static_cast<size_t>(n));
        ASSERT_EQ(Yb[0].size(), b.parameters.size());
        // π_base in the standard parameters' symbols, given random values.
        std::vector<GiNaC::symbol> with_pi = s.symbols;
        for (const auto& p : s.r.standard) with_pi.push_back(p.symbol);
        const eomgen::Evaluator Yr(flatten(s.a.Y), s.symbols), Yrb(flatten(Yb), s.symbols),
            pi_base(b.parameters, with_pi);
        std::mt19937 rng(31);
        const int states = 60;
        MatrixXd W(states * n, s.r.standard.size());
        double worst = 0;
        for (int k = 0; k < states; ++k) {
            s.random(rng);
            VectorXd pi(s.r.standard.size());
            std::vector<double> x = s.x;
            for (Eigen::Index p = 0; p < pi.size(); ++p) x.push_back(pi[p] = uniform(rng, -1.0, 1.0));
            const std::vector<double> y = Yr(s.x);
            W.middleRows(k * n, n) =
                Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(y.data(), n, pi.size());
            worst = eomgen::test::worst_of(worst, eomgen::test::rel_err(times(Yrb(s.x), values(pi_base, x), n),
                                                                        times(y, pi, n)));
        }
        EXPECT_LE(worst, 1e-9);
        EXPECT_EQ(column_scaled_rank(W), static_cast<int>(b.parameters.size()));
    }
    EXPECT_GE(derived, 13);
}

TEST(AdaptiveRegressor, ExamPlanarTwoLinkIsSlotineLiTextbookForm) {
    // Slotine & Li's two-link arm: C = h [[-qd2, -(qd1 + qd2)], [qd1, 0]], h = L1 mcx2 sin q2
    // for the first moment of link 2 along it, so the velocity part of mcx2's column is
    // -L1 sin q2 (qd2 qd_r1 + (qd1 + qd2) qd_r2) in tau1 and L1 sin q2 qd1 qd_r1 in tau2;
    // Izz2's column is qdd_r1 + qdd_r2 in both rows.
    const Model m = eomgen::builtin_model();
    AdaptiveCase s(m);
    size_t mcx2 = 0, izz2 = 0;
    for (size_t k = 0; k < s.r.standard.size(); ++k) {
        if (s.r.standard[k].name == "mcx2") mcx2 = k;
        if (s.r.standard[k].name == "Izz2") izz2 = k;
    }
    ASSERT_GT(mcx2, 0u);
    EXPECT_EQ(s.a.qd_r[0].get_name(), "theta1_dot_r");
    EXPECT_EQ(s.a.qdd_r[1].get_name(), "theta2_ddot_r");
    const eomgen::Evaluator Yr(flatten(s.a.Y), s.symbols);
    const double L1 = m.find_parameter("L1")->value.value();
    const size_t cols = s.r.standard.size();
    std::mt19937 rng(2);
    for (int k = 0; k < 10; ++k) {
        s.random(rng);
        std::vector<double> at_rest = s.x;
        std::fill(at_rest.begin() + 2, at_rest.begin() + 6, 0.0);
        std::fill(at_rest.begin() + static_cast<long>(s.ref), at_rest.end(), 0.0);
        std::vector<double> no_qdd_r = s.x;
        no_qdd_r[s.ref + 2] = no_qdd_r[s.ref + 3] = 0.0;
        const std::vector<double> y = Yr(no_qdd_r), g = Yr(at_rest), full = Yr(s.x);
        const double h = L1 * std::sin(s.q()[1]);
        const double *qd = s.qd(), *qd_r = s.qd_r(), *qdd_r = s.qdd_r();
        EXPECT_NEAR(y[mcx2] - g[mcx2], -h * (qd[1] * qd_r[0] + (qd[0] + qd[1]) * qd_r[1]), 1e-12);
        EXPECT_NEAR(y[cols + mcx2] - g[cols + mcx2], h * qd[0] * qd_r[0], 1e-12);
        EXPECT_NEAR(full[izz2], qdd_r[0] + qdd_r[1], 1e-12);
        EXPECT_NEAR(full[cols + izz2], qdd_r[0] + qdd_r[1], 1e-12);
    }
}

TEST(AdaptiveRegressor, ExamReferenceNamesAvoidTheModelsNames) {
    // A parameter already called theta1_dot_r: the reference velocity gets another name.
    const Model m = eomgen::parse_model(R"(name: taken
gravity: [0, -9.81, 0]
parameters:
  theta1_dot_r: {value: 0.5}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    mass: 1
    com: [theta1_dot_r, 0, 0]
)",
                                        "<taken>");
    const Regressor r = eomgen::standard_regressor(m);
    const AdaptiveRegressor a = eomgen::adaptive_regressor(m, r);
    EXPECT_EQ(a.qd_r[0].get_name(), "theta1_dot_r_");
    EXPECT_EQ(a.qdd_r[0].get_name(), "theta1_ddot_r");
}

TEST(AdaptiveRegressorCli, ExamDeriveRegressorAdaptiveJsonSummaryAndLatex) {
    const std::string dir = eomgen::test::make_temp_dir("adaptive_regressor_cli");
    const auto r = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive --regressor --adaptive --json " +
                                             dir + "/two.json --latex " + dir + "/two.tex");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("Adaptive-control form: Y_r(q, qd, qd_r, qdd_r) pi"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("reference velocities qd_r: theta1_dot_r, theta2_dot_r"), std::string::npos) << r.output;
    const auto j = nlohmann::json::parse(eomgen::test::read_file(dir + "/two.json"));
    const auto& reg = j.at("regressor");
    EXPECT_EQ(reg.at("reference_velocities"), nlohmann::json::parse(R"(["theta1_dot_r", "theta2_dot_r"])"));
    EXPECT_EQ(reg.at("reference_accelerations"), nlohmann::json::parse(R"(["theta1_ddot_r", "theta2_ddot_r"])"));
    ASSERT_EQ(reg.at("Y_adaptive").size(), 2u);
    EXPECT_EQ(reg.at("Y_adaptive")[1].size(), 20u);
    ASSERT_EQ(reg.at("Y_base_adaptive").size(), 2u);
    EXPECT_EQ(reg.at("Y_base_adaptive")[0].size(), 6u);
    EXPECT_EQ(reg.at("Y_base_adaptive")[0][2], "theta1_ddot_r");  // Izz1's column: qdd_r1 in tau1
    EXPECT_EQ(reg.at("Y_base")[0][2], "theta1_ddot");
    const std::string tex = eomgen::test::read_file(dir + "/two.tex");
    EXPECT_NE(tex.find("\\subsection{Adaptive-control form}"), std::string::npos);
    EXPECT_NE(tex.find("C(q, \\dot q)\\,\\dot q_r"), std::string::npos);
    // Without --adaptive, none of it; --adaptive alone is a usage error.
    const auto plain = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q --regressor --json -", false);
    ASSERT_EQ(plain.status, 0);
    EXPECT_FALSE(nlohmann::json::parse(plain.output).at("regressor").contains("Y_adaptive"));
    const auto alone = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q --adaptive");
    EXPECT_EQ(alone.status, 2) << alone.output;
    EXPECT_NE(alone.output.find("--regressor"), std::string::npos) << alone.output;
}

}  // namespace
