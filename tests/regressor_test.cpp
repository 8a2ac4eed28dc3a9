// The standard regressor (src/dynamics/regressor.cpp) and the base parameters
// (src/dynamics/base_parameters.cpp) against independent references:
//  - Y π = τ of the plain numeric world-frame Newton–Euler (support/numeric_rne, with
//    springs, damping, rotors and friction) at random states, on every shipped model,
//    seeded random chains and trees and CAD-style chains;
//  - the number of base parameters equals the numeric rank of Y stacked over many
//    random states (Eigen's column-pivoting QR, computed here), and Y_base π_base = τ.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/regressor.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"
#include "simplification/evaluator.hpp"
#include "support/compare.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/regressor_cases.hpp"
#include "support/run_command.hpp"
#include "support/state_inputs.hpp"
#include "support/test_paths.hpp"

namespace {

using eomgen::Model;
using Eigen::VectorXd;
using GiNaC::ex;

using eomgen::test::flatten;

using eomgen::test::Inputs;
using eomgen::test::inputs_of;
using eomgen::test::random_state;

// Y π at a state, as an n vector, from the row-major values of Y and π.
VectorXd times(const std::vector<double>& Y, const std::vector<double>& pi, int n) {
    VectorXd tau = VectorXd::Zero(n);
    const size_t cols = pi.size();
    for (int i = 0; i < n; ++i)
        for (size_t c = 0; c < cols; ++c) tau[i] += Y[i * cols + c] * pi[c];
    return tau;
}

double relative_difference(const VectorXd& a, const VectorXd& b) {
    return (a - b).norm() / std::max(1.0, b.norm());
}

// The worst relative difference, over 40 random states, between Y π (Y's entries
// and π's values as expressions) and the numeric Newton–Euler τ with everything.
// With `overrides`, at those parameter values instead of the defaults.
double worst_against_numeric_rne(const Model& m, const eomgen::ExMatrix& Y_ex, const std::vector<ex>& pi_ex,
                                 unsigned seed, const std::map<std::string, double>& overrides = {}) {
    Inputs in = inputs_of(m);
    for (size_t k = 0; k < m.parameters.size(); ++k) {
        auto it = overrides.find(m.parameters[k].name);
        if (it != overrides.end()) in.values[3 * static_cast<size_t>(m.dof()) + k] = it->second;
    }
    const eomgen::Evaluator Y(flatten(Y_ex), in.symbols);
    const eomgen::Evaluator pi(pi_ex, in.symbols);
    const eomgen::test::NumericModel num(m, overrides);
    std::mt19937 rng(seed);
    double worst = 0;
    const int n = m.dof();
    for (int k = 0; k < 40; ++k) {
        random_state(m, rng, in.values);
        const VectorXd q = Eigen::Map<VectorXd>(in.values.data(), n);
        const VectorXd qd = Eigen::Map<VectorXd>(in.values.data() + n, n);
        const VectorXd qdd = Eigen::Map<VectorXd>(in.values.data() + 2 * n, n);
        const VectorXd ref = eomgen::test::inverse_dynamics_full(num, q, qd, qdd);
        worst = eomgen::test::worst_of(worst, relative_difference(times(Y(in.values), pi(in.values), n), ref));
    }
    return worst;
}

TEST(Regressor, CheckYPiEqualsNumericNewtonEulerTau) {
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const eomgen::Regressor r = eomgen::standard_regressor(m);
        ASSERT_EQ(r.Y.size(), static_cast<size_t>(m.dof()));
        EXPECT_GE(r.standard.size(), 10 * m.links.size());
        const double worst = worst_against_numeric_rne(m, r.Y, eomgen::standard_values(r), 7);
        EXPECT_LE(worst, 1e-9);
    }
}

// The two orders of projection (RegressorForm) give the same Y entry by entry, as
// plain expressions and as the straight-line programs the code is made from, and
// the projected order's Y π is the numeric Newton–Euler τ on its own.
TEST(Regressor, CheckProjectedAxesEqualCarriedWrenchesEntryByEntry) {
    using eomgen::RegressorForm;
    for (const auto& c : eomgen::test::regressor_cases()) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const eomgen::Regressor carried = eomgen::standard_regressor(m, RegressorForm::CarriedWrenches);
        const eomgen::Regressor projected = eomgen::standard_regressor(m, RegressorForm::ProjectedAxes);
        ASSERT_EQ(projected.standard.size(), carried.standard.size());
        for (size_t k = 0; k < carried.standard.size(); ++k) EXPECT_EQ(projected.standard[k].name, carried.standard[k].name);
        EXPECT_LE(worst_against_numeric_rne(m, projected.Y, eomgen::standard_values(projected), 23), 1e-9);
        Inputs in = inputs_of(m);
        const eomgen::Evaluator a(flatten(carried.Y), in.symbols), b(flatten(projected.Y), in.symbols);
        const eomgen::Evaluator pa(eomgen::inline_program(eomgen::standard_regressor_program(m, RegressorForm::CarriedWrenches)),
                                   in.symbols);
        const eomgen::Evaluator pb(eomgen::inline_program(eomgen::standard_regressor_program(m, RegressorForm::ProjectedAxes)),
                                   in.symbols);
        std::mt19937 rng(29);
        double worst = 0, largest = 0;
        for (int k = 0; k < 10; ++k) {
            random_state(m, rng, in.values);
            const auto ya = a(in.values), yb = b(in.values), ypa = pa(in.values), ypb = pb(in.values);
            ASSERT_EQ(yb.size(), ya.size());
            ASSERT_EQ(ypa.size(), ya.size());
            ASSERT_EQ(ypb.size(), ya.size());
            for (size_t e = 0; e < ya.size(); ++e) {
                const double scale = std::max(1.0, std::abs(ya[e]));
                largest = eomgen::test::worst_of(largest, std::abs(ya[e]));
                worst = std::max({worst, std::abs(yb[e] - ya[e]) / scale, std::abs(ypa[e] - ya[e]) / scale,
                                  std::abs(ypb[e] - ya[e]) / scale});
            }
        }
        EXPECT_LE(worst, 1e-9);
        EXPECT_GT(largest, 0.0);  // the comparison is not of zeros only
    }
}

TEST(Regressor, ExamPlanarTwoLinkColumns) {
    // Lecture 1's arm: τ1 from Izz1 is q̈1 alone, from Izz2 q̈1 + q̈2; m1's column is zero
    // (its frame's origin sits on joint 1's axis).
    const Model m = eomgen::builtin_model();
    const eomgen::Regressor r = eomgen::standard_regressor(m);
    ASSERT_EQ(r.standard.size(), 20u);
    EXPECT_EQ(r.standard[0].name, "m1");
    EXPECT_EQ(r.standard[1].name, "mcx1");
    EXPECT_EQ(r.standard[9].name, "Izz1");
    EXPECT_EQ(r.standard[19].name, "Izz2");
    const auto qdd = m.qdd();
    EXPECT_TRUE((r.Y[0][9] - qdd[0]).expand().is_zero());
    EXPECT_TRUE(r.Y[1][9].is_zero());
    EXPECT_TRUE((r.Y[0][19] - qdd[0] - qdd[1]).expand().is_zero());
    EXPECT_TRUE((r.Y[1][19] - qdd[0] - qdd[1]).expand().is_zero());
    EXPECT_TRUE(r.Y[0][0].expand().is_zero());
    EXPECT_TRUE(r.Y[1][0].is_zero());
}

// The numeric rank of Y stacked over 60 random states at the parameters' defaults
// (Eigen's column-pivoting QR, a threshold relative to the largest pivot).
int numeric_rank(const Model& m, const eomgen::Regressor& r) {
    Inputs in = inputs_of(m);
    const eomgen::Evaluator Y(flatten(r.Y), in.symbols);
    const int n = m.dof(), cols = static_cast<int>(r.standard.size());
    const int states = 60;
    Eigen::MatrixXd W(states * n, cols);
    std::mt19937 rng(3);
    for (int s = 0; s < states; ++s) {
        random_state(m, rng, in.values);
        const auto y = Y(in.values);
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < cols; ++c) W(s * n + i, c) = y[i * cols + c];
    }
    // Columns scaled to unit norm (zero columns stay zero), so the threshold is scale-free.
    for (int c = 0; c < cols; ++c)
        if (W.col(c).norm() > 1e-12 * W.norm()) W.col(c) /= W.col(c).norm();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(W);
    qr.setThreshold(1e-9);
    return static_cast<int>(qr.rank());
}

TEST(BaseParameters, CheckCountIsNumericRankAndYBasePiBaseIsTau) {
    int derived = 0, refused = 0;
    const auto cases = eomgen::test::regressor_cases();
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const Model& m = c.model;
        const eomgen::Regressor r = eomgen::standard_regressor(m);
        eomgen::BaseParameters b;
        try {
            b = eomgen::base_parameters(m, r);
        } catch (const eomgen::BaseParameterError& e) {
            // None is refused: the random chains' decimal rpy angles beside symbolic
            // lengths get coefficients fitted as polynomials in the lengths.
            ADD_FAILURE() << "refused: " << e.what();
            ++refused;
            continue;
        }
        ++derived;
        EXPECT_EQ(static_cast<int>(b.parameters.size()), numeric_rank(m, r));
        ASSERT_EQ(b.Y_base.size(), static_cast<size_t>(m.dof()));
        const double worst = worst_against_numeric_rne(m, b.Y_base, eomgen::base_values(r, b), 17);
        EXPECT_LE(worst, 1e-9);
        // The coefficients hold for other values of the geometry's symbols too (they
        // are fitted at random ones where the model has decimals next to symbols):
        // every parameter 0.7 to 1.3 times its default.
        std::mt19937 e(5u);
        std::map<std::string, double> other;
        for (const auto& p : m.parameters) other[p.name] = (p.value ? *p.value : 1.0) * (0.7 + 0.6 * (e() / 4294967296.0));
        EXPECT_LE(worst_against_numeric_rne(m, b.Y_base, eomgen::base_values(r, b), 19, other), 1e-9) << "other geometry";
    }
    EXPECT_EQ(refused, 0);
    EXPECT_EQ(derived, static_cast<int>(cases.size()));
}

TEST(BaseParameters, CheckGeometryTypedToNineDigitsGivesApproximateDependencies) {
    // 3.14159265 for pi (3.6e-9 short) makes columns that exact geometry makes dependent
    // dependent only to about 1e-9 of their terms. Step 1 (1e-7) judges them dependent;
    // the relation must then pass its check, be reported, and reproduce τ to that order.
    for (const char* file : {"typed_pi_cad6.yaml", "typed_pi_cad6_symbolic.yaml"}) {
        SCOPED_TRACE(file);
        const Model m = eomgen::load_model(eomgen::test::source_dir() + "/tests/regressor/" + file);
        const eomgen::Regressor r = eomgen::standard_regressor(m);
        eomgen::BaseParameters b;
        ASSERT_NO_THROW(b = eomgen::base_parameters(m, r));
        EXPECT_FALSE(b.exact);
        EXPECT_GT(b.relation_error, 1e-12);
        EXPECT_LT(b.relation_error, 1e-7);
        EXPECT_LE(worst_against_numeric_rne(m, b.Y_base, eomgen::base_values(r, b), 23), 1e-6);
        EXPECT_LE(worst_against_numeric_rne(m, r.Y, eomgen::standard_values(r), 29), 1e-9);
    }
}

TEST(BaseParameters, ExamPlanarTwoLinkIsTheTextbookGrouping) {
    // Lecture 1's arm (gravity in the plane): the classic base parameters are
    // mcx1 + L1 m2, mcy1, Izz1 + L1² m2, mcx2, mcy2, Izz2 (Gautier & Khalil).
    const Model m = eomgen::builtin_model();
    const eomgen::Regressor r = eomgen::standard_regressor(m);
    const eomgen::BaseParameters b = eomgen::base_parameters(m, r);
    ASSERT_EQ(b.parameters.size(), 6u);
    EXPECT_TRUE(b.exact);
    GiNaC::symtab names;
    for (const auto& p : r.standard) names[p.name] = p.symbol;
    const GiNaC::ex L1 = m.find_parameter("L1")->symbol;
    const std::vector<ex> expected = {names["mcx1"] + L1 * names["m2"], names["mcy1"], names["Izz1"] + L1 * L1 * names["m2"],
                                      names["mcx2"], names["mcy2"], names["Izz2"]};
    for (size_t k = 0; k < expected.size(); ++k)
        EXPECT_TRUE((b.parameters[k] - expected[k]).expand().is_zero()) << b.parameters[k];
}

TEST(RegressorCli, ExamDeriveRegressorJsonSummaryAndLatex) {
    const std::string dir = eomgen::test::make_temp_dir("regressor_cli");
    const auto r = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive --regressor --json " + dir +
                                             "/two.json --latex " + dir + "/two.tex");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("20 standard parameters, 6 base parameters"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pi_base1 = L1*m2+mcx1"), std::string::npos) << r.output;
    const auto j = nlohmann::json::parse(eomgen::test::read_file(dir + "/two.json"));
    const auto& reg = j.at("regressor");
    ASSERT_EQ(reg.at("standard").size(), 20u);
    EXPECT_EQ(reg.at("standard")[4], "Ixx1");
    ASSERT_EQ(reg.at("Y").size(), 2u);
    EXPECT_EQ(reg.at("Y")[0].size(), 20u);
    ASSERT_EQ(reg.at("base").size(), 6u);
    EXPECT_EQ(reg.at("base")[2], "L1^2*m2+Izz1");
    EXPECT_EQ(reg.at("Y_base")[1].size(), 6u);
    EXPECT_EQ(reg.at("Y_base")[0][2], "theta1_ddot");  // Izz1's column: qdd1 in tau1
    EXPECT_TRUE(reg.at("assumptions").empty());
    EXPECT_NE(eomgen::test::read_file(dir + "/two.tex").find("\\section{Inertial parameters}"), std::string::npos);
    // Without --regressor, no regressor key.
    const auto plain = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q --json -", false);
    ASSERT_EQ(plain.status, 0);
    EXPECT_FALSE(nlohmann::json::parse(plain.output).contains("regressor"));
    // PUMA 560: 36 base parameters, none dividing by a length (inertias absorb masses).
    const auto puma = eomgen::test::run_command(eomgen::test::eomgen_binary() + " derive -q --regressor --json - " +
                                                    eomgen::test::model_path("puma560.yaml"),
                                                false);
    ASSERT_EQ(puma.status, 0);
    const auto pj = nlohmann::json::parse(puma.output).at("regressor");
    EXPECT_EQ(pj.at("base").size(), 36u);
    EXPECT_TRUE(pj.at("assumptions").empty());
    EXPECT_NE(std::find(pj.at("base").begin(), pj.at("base").end(), "Izz6"), pj.at("base").end());
}

}  // namespace
