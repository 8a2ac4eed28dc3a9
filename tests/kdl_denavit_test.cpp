// eomgen's derived dynamics of every DH and MDH model (models/*.yaml and
// tests/datasheet/*.yaml whose links are all placed by dh/mdh: PUMA 560, KUKA iiwa 7,
// UR5, Panda (MDH) and the three datasheet arms) against Orocos KDL on
// a chain built from the model file's RAW rows with KDL's own conventions
// (KDL::Frame::DH, KDL::Frame::DH_Craig1989; support/kdl_denavit), not from eomgen's
// DH reduction: M, tau, G and H, Lagrange and Newton–Euler, at random states, 1e-9
// relative. The generated headers of the DH models are checked against the same
// chain in cpp_emitter_check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model.hpp"
#include "support/compare.hpp"
#include "support/dynamics_evaluator.hpp"
#include "support/kdl_denavit.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/test_paths.hpp"

namespace {

namespace fs = std::filesystem;
namespace t = eomgen::test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kTol = 1e-9;

std::vector<std::string> denavit_models() {
    std::vector<std::string> out;
    for (const std::string& dir : {t::source_dir() + "/models", t::source_dir() + "/tests/datasheet"})
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string p = e.path().string();
            if (e.path().extension() == ".yaml" && p.find(".expected.") == std::string::npos && t::is_denavit_model(p))
                out.push_back(p);
        }
    std::sort(out.begin(), out.end());
    return out;
}

eomgen::DeriveOptions never_simplify() {
    eomgen::DeriveOptions o;
    o.simplify = eomgen::SimplifyMode::Never;
    return o;
}

// Which files are compared: every DH/MDH model, so that none silently drops out.
TEST(KdlDenavit, FindsTheDhAndMdhModels) {
    std::vector<std::string> names;
    for (const auto& p : denavit_models()) names.push_back(fs::path(p).stem().string());
    for (const char* expected : {"puma560", "kuka_iiwa7", "ur5", "panda", "dh4_datasheet", "mdh4_datasheet",
                                 "puma_datasheet"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(KdlDenavit, DerivedDynamicsAgreeWithKdlOnTheRawRows) {
    const auto files = denavit_models();
    ASSERT_FALSE(files.empty());
    for (const auto& path : files) {
        SCOPED_TRACE(path);
        const eomgen::Model model = eomgen::load_model(path);
        const t::NumericModel m(model);
        const t::KdlOracle kdl(t::kdl_chain_from_denavit(path, model, m), m.gravity);
        const VectorXd rotors = t::reflected_inertias(m);
        const t::DynamicsEvaluator lagrange(model, eomgen::derive_lagrange(model, never_simplify()));
        const t::DynamicsEvaluator newton_euler(model, eomgen::derive_newton_euler(model, never_simplify()));
        std::mt19937 rng(424242);
        const int n = m.dof();
        for (int k = 0; k < 100; ++k) {
            SCOPED_TRACE("state " + std::to_string(k));
            const VectorXd q = t::random_vector(rng, n, 3.0), qd = t::random_vector(rng, n, 2.0),
                           qdd = t::random_vector(rng, n, 3.0);
            const MatrixXd M_ref = kdl.mass_matrix(q) + MatrixXd(rotors.asDiagonal());
            const VectorXd G_ref = kdl.gravity(q) + t::spring_forces(m, q);
            const VectorXd D_ref = t::damping_forces(m, qd) + t::friction_forces(m, qd);
            const VectorXd tau_ref = kdl.inverse_dynamics(q, qd, qdd) + rotors.cwiseProduct(qdd) +
                                     t::spring_forces(m, q) + D_ref;
            const VectorXd H_ref = kdl.coriolis(q, qd);
            for (const auto* d : {&lagrange, &newton_euler}) {
                SCOPED_TRACE(d == &lagrange ? "Lagrange" : "Newton-Euler");
                const auto v = (*d)(q, qd, qdd);
                ASSERT_LT(t::rel_err(v.M, M_ref), kTol) << "M";
                ASSERT_LT(t::rel_err(v.tau, tau_ref), kTol) << "tau";
                ASSERT_LT(t::rel_err(v.G, G_ref), kTol) << "G";
                ASSERT_LT(t::rel_err(v.H, H_ref), kTol) << "H";
            }
        }
    }
}

// The comparison can fail: the same rows read in the other convention give a
// different arm, which KDL's dynamics tell apart far beyond the tolerance.
TEST(KdlDenavit, SwappedConventionsAreDetected) {
    for (const auto& path : denavit_models()) {
        SCOPED_TRACE(path);
        const eomgen::Model model = eomgen::load_model(path);
        const t::NumericModel m(model);
        const t::KdlOracle right(t::kdl_chain_from_denavit(path, model, m), m.gravity);
        const t::KdlOracle wrong(t::kdl_chain_from_denavit(path, model, m, /*swap_conventions=*/true), m.gravity);
        std::mt19937 rng(7);
        const int n = m.dof();
        double worst = 0;
        for (int k = 0; k < 10; ++k) {
            const VectorXd q = t::random_vector(rng, n, 3.0), qd = t::random_vector(rng, n, 2.0),
                           qdd = t::random_vector(rng, n, 3.0);
            worst = t::worst_of(worst, t::rel_err(wrong.inverse_dynamics(q, qd, qdd), right.inverse_dynamics(q, qd, qdd)));
        }
        EXPECT_GT(worst, 1e-3);
        EXPECT_TRUE(std::isfinite(worst));
    }
}

}  // namespace
