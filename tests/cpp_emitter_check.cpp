// The generated C++ of one model, compiled with -Wall -Wextra -Wpedantic -Werror
// and checked at 1000 random states against the independent references: the
// numeric Newton–Euler of support/numeric_rne and Orocos KDL (support/kdl_oracle,
// chains and trees; for DH/MDH models also KDL's chain from the raw dh/mdh rows,
// support/kdl_denavit).
// Linked by tests/CMakeLists.txt (eomgen_cpp_check) into one checker per model,
// with the model's part (cpp_emitter_check_model.cpp) that compiles its two
// headers: runtime parameters (eom::check_runtime) and every parameter baked
// (eom::check_baked). Compiled once for all models.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <random>

#include <Eigen/SVD>

#include "cpp_emitter_check.hpp"
#include "model/model.hpp"
#include "model/model_loader.hpp"
#include "support/compare.hpp"
#include "support/kdl_denavit.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"

namespace {

namespace t = eomgen::test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kStates = 1000;
constexpr double kTol = 1e-9;

using t::rel_err;  // NaN-safe: +inf when anything is not finite

struct State {
    VectorXd q, qd, qdd;
};

State random_state(const t::NumericModel& m, std::mt19937& e) {
    State s{VectorXd(m.dof()), VectorXd(m.dof()), VectorXd(m.dof())};
    for (int i = 0; i < m.dof(); ++i) {
        const bool prismatic = m.links[m.coordinate_links[i]].type == eomgen::JointType::Prismatic;
        s.q[i] = prismatic ? t::uniform(e, -1.0, 1.0) : t::uniform(e, -M_PI, M_PI);
        s.qd[i] = t::uniform(e, -2.0, 2.0);
        s.qdd[i] = t::uniform(e, -3.0, 3.0);
    }
    return s;
}

// Every generated function against the references at parameters `p` (the numeric
// model `m` evaluated at the same values). KDL knows neither rotors, springs,
// damping nor friction: those enter its side from the model's values directly
// (reflected r^2 J_m on M's diagonal and r^2 J_m qdd in tau; k (q - rest); b qd;
// b_v qd + f_c tanh(qd / eps) or f_c sign(qd)), so that tau - D(qd) is compared with
// KDL and D = tau(q, qd, 0) - H - G with the friction formula. `raw_dh`, when given,
// is KDL's chain built from the model file's raw dh/mdh rows (support/kdl_denavit).
void check_state(const t::NumericModel& m, const t::KdlOracle& kdl, const State& s, const double* p,
                 const t::KdlOracle* raw_dh = nullptr) {
    const t::GeneratedFunctions& rt = t::runtime_header();
    const VectorXd q = s.q, qd = s.qd, qdd = s.qdd;
    const VectorXd springs = t::spring_forces(m, q);
    const VectorXd D_ref = t::damping_forces(m, qd) + t::friction_forces(m, qd);
    const VectorXd rotors = t::reflected_inertias(m);
    const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, p);
    ASSERT_LT(rel_err(tau, t::inverse_dynamics_full(m, q, qd, qdd)), kTol) << "tau vs numeric Newton-Euler";
    const VectorXd kdl_tau = kdl.inverse_dynamics(q, qd, qdd) + rotors.cwiseProduct(qdd) + springs;
    ASSERT_LT(rel_err(tau - D_ref, kdl_tau), kTol) << "tau - D vs KDL";
    const MatrixXd M = rt.mass_matrix(s.q, p);
    ASSERT_LT(rel_err(M, t::mass_matrix(m, q)), kTol) << "M vs numeric";
    const MatrixXd kdl_M = kdl.mass_matrix(q) + MatrixXd(rotors.asDiagonal());
    ASSERT_LT(rel_err(M, kdl_M), kTol) << "M vs KDL";
    const VectorXd G = rt.gravity(s.q, p);
    ASSERT_LT(rel_err(G, t::gravity(m, q) + springs), kTol) << "G vs numeric";
    ASSERT_LT(rel_err(G, kdl.gravity(q) + springs), kTol) << "G vs KDL";
    const VectorXd Cqd = rt.coriolis(s.q, s.qd, p) * s.qd;
    ASSERT_LT(rel_err(Cqd, t::bias(m, q, qd)), kTol) << "C qd vs numeric H";
    ASSERT_LT(rel_err(Cqd, kdl.coriolis(q, qd)), kTol) << "C qd vs KDL";
    const VectorXd H = rt.bias(s.q, s.qd, p);
    ASSERT_LT(rel_err(H, t::bias(m, q, qd)), kTol) << "H vs numeric";
    const VectorXd zero = VectorXd::Zero(m.dof());
    const VectorXd D = rt.inverse_dynamics(s.q, s.qd, zero, p) - H - G;
    ASSERT_LT(rel_err(D, D_ref), kTol) << "D = tau(q, qd, 0) - H - G vs damping + friction";
    ASSERT_LT(rel_err(rt.kinetic_energy(s.q, s.qd, p), t::kinetic_energy(m, q, qd)), kTol) << "T";
    ASSERT_LT(rel_err(rt.potential_energy(s.q, p), t::potential_energy(m, q)), kTol) << "V";
    if (raw_dh) {
        ASSERT_LT(rel_err(M, raw_dh->mass_matrix(q) + MatrixXd(rotors.asDiagonal())), kTol) << "M vs raw-DH KDL";
        ASSERT_LT(rel_err(tau - D_ref, raw_dh->inverse_dynamics(q, qd, qdd) + rotors.cwiseProduct(qdd) + springs), kTol)
            << "tau - D vs raw-DH KDL";
        ASSERT_LT(rel_err(G, raw_dh->gravity(q) + springs), kTol) << "G vs raw-DH KDL";
        ASSERT_LT(rel_err(H, raw_dh->coriolis(q, qd)), kTol) << "H vs raw-DH KDL";
    }
}

// Random wrenches on the links (6 × links), force and moment each in [-5, 5].
MatrixXd random_wrenches(const t::NumericModel& m, std::mt19937& e) {
    MatrixXd w(6, static_cast<long>(m.links.size()));
    for (long c = 0; c < w.cols(); ++c)
        for (long r = 0; r < 6; ++r) w(r, c) = t::uniform(e, -5.0, 5.0);
    return w;
}

// The kinematics of every frame against KDL (poses by ChainFkSolverPos_recursive,
// Jacobians by ChainJntToJacSolver / TreeJntToJacSolver, J̇ q̇ by
// ChainJntToJacDotSolver), the centre of mass against the model's centres of mass
// placed by KDL's link frames, and inverse dynamics with external wrenches against
// KDL's Newton–Euler with the same wrenches (and against -Σ J_kᵀ f_k of KDL's Jacobians).
void check_kinematics(const t::NumericModel& m, const t::KdlOracle& kdl, const State& s, const MatrixXd& wrenches,
                      const double* p) {
    const t::GeneratedFunctions& rt = t::runtime_header();
    const VectorXd &q = s.q, &qd = s.qd, &qdd = s.qdd;
    ASSERT_EQ(rt.n_links, static_cast<int>(m.links.size()));
    ASSERT_EQ(rt.frame_names.size(), m.links.size() + m.frames.size());
    VectorXd wrench_forces = VectorXd::Zero(m.dof());
    // Every frame at once: another program (shared across the frames), the same values.
    const std::vector<Eigen::Matrix4d> all_poses = rt.frame_poses(q, p);
    const std::vector<MatrixXd> all_jacobians = rt.frame_jacobians(q, p);
    ASSERT_EQ(all_poses.size(), rt.frame_names.size());
    ASSERT_EQ(all_jacobians.size(), rt.frame_names.size());
    for (size_t k = 0; k < rt.frame_names.size(); ++k) {
        const int frame = static_cast<int>(k);
        SCOPED_TRACE("frame " + rt.frame_names[k]);
        ASSERT_EQ(rt.frame_names[k], k < m.links.size() ? m.links[k].name : m.frames[k - m.links.size()].name);
        const MatrixXd kdl_pose = kdl.frame_pose(q, frame);
        ASSERT_LT(rel_err(MatrixXd(rt.frame_pose(frame, q, p)), kdl_pose), kTol) << "pose vs KDL";
        ASSERT_LT(rel_err(MatrixXd(all_poses[k]), kdl_pose), kTol) << "frame_poses vs KDL";
        ASSERT_LT(rel_err(MatrixXd(all_poses[k]), MatrixXd(rt.frame_pose(frame, q, p))), 1e-12) << "frame_poses vs frame_pose";
        const MatrixXd J = rt.frame_jacobian(frame, q, p);
        const MatrixXd kdl_J = kdl.frame_jacobian(q, frame);
        ASSERT_LT(rel_err(J, kdl_J), kTol) << "Jacobian vs KDL";
        ASSERT_LT(rel_err(all_jacobians[k], kdl_J), kTol) << "frame_jacobians vs KDL";
        ASSERT_LT(rel_err(all_jacobians[k], J), 1e-12) << "frame_jacobians vs frame_jacobian";
        ASSERT_LT(rel_err(rt.frame_jacobian_dot_qd(frame, q, qd, p), kdl.frame_jacobian_dot_qd(q, qd, frame)), kTol)
            << "Jdot qd vs KDL";
        if (k < m.links.size()) wrench_forces += J.transpose() * wrenches.col(static_cast<long>(k));
    }
    // Out of range: NaN.
    EXPECT_TRUE(std::isnan(rt.frame_pose(-1, q, p)(0, 0)));
    EXPECT_TRUE(std::isnan(rt.frame_jacobian(static_cast<int>(rt.frame_names.size()), q, p)(0, 0)));
    // Centre of mass: the model's centres of mass placed by KDL's link frames.
    const std::vector<Eigen::Isometry3d> X = kdl.link_frames(q);
    double mass = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < m.links.size(); ++i) {
        mass += m.links[i].mass;
        moment += m.links[i].mass * (X[i] * m.links[i].com);
    }
    if (mass > 0) {
        ASSERT_LT(rel_err(VectorXd(rt.center_of_mass(q, p)), VectorXd(moment / mass)), kTol) << "centre of mass";
    }
    // tau with wrenches - tau without them = -Σ J_kᵀ f_k, by KDL's Newton–Euler with the wrenches.
    const VectorXd by_wrenches = rt.inverse_dynamics_wrenches(q, qd, qdd, wrenches, p) - rt.inverse_dynamics(q, qd, qdd, p);
    const VectorXd kdl_by_wrenches = kdl.inverse_dynamics(q, qd, qdd, wrenches) - kdl.inverse_dynamics(q, qd, qdd);
    ASSERT_LT(rel_err(by_wrenches, kdl_by_wrenches), kTol) << "external wrenches vs KDL's RNE";
    ASSERT_LT(rel_err(by_wrenches, -wrench_forces), kTol) << "external wrenches vs -sum J_k' f_k";
}

// Forward dynamics is checked where M(q) is well conditioned (a link with mass but
// no inertia on a joint's axis, as in the datasheet arms, makes it singular).
bool well_conditioned(const t::NumericModel& m, const VectorXd& q) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(t::mass_matrix(m, q));
    return !m.has_massless_link() &&
           eig.eigenvalues().minCoeff() > 1e-6 * std::max(1.0, eig.eigenvalues().maxCoeff());
}

// KDL's chain from the raw dh/mdh rows of the model file, when it is a DH model.
std::unique_ptr<t::KdlOracle> raw_dh_oracle(const eomgen::Model& model, const t::NumericModel& m) {
    if (!t::is_denavit_model(t::kModelPath)) return nullptr;
    return std::make_unique<t::KdlOracle>(t::kdl_chain_from_denavit(t::kModelPath, model, m), m.gravity);
}

TEST(CppEmitterCheck, AgreesWithReferencesAtDefaults) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    const t::NumericModel m(model);
    const t::GeneratedFunctions& rt = t::runtime_header();
    const t::GeneratedFunctions& bk = t::baked_header();
    ASSERT_EQ(m.dof(), rt.dof);
    ASSERT_EQ(m.dof(), bk.dof);
    // One double per parameter, model order, holding the model's defaults.
    ASSERT_EQ(rt.defaults.size(), model.parameters.size());
    if (!model.parameters.empty()) {
        ASSERT_EQ(rt.parameter_bytes, model.parameters.size() * sizeof(double));
        // To the last bits: the header writes the model file's decimals, which C++
        // rounds correctly, and the model holds GiNaC's conversion of them, which can
        // be one unit in the last place off (0.09676038 -> 0.096760380000000007).
        for (size_t i = 0; i < model.parameters.size(); ++i) {
            const double v = model.parameters[i].value.value_or(0.0);
            EXPECT_LE(std::abs(rt.defaults[i] - v), 4e-16 * std::abs(v)) << model.parameters[i].name;
        }
    }
    EXPECT_TRUE(bk.defaults.empty()) << "every parameter baked";
    const t::KdlOracle kdl(m);
    const auto raw_dh = raw_dh_oracle(model, m);
    std::mt19937 e(20240611u);
    const double* p = rt.defaults.empty() ? nullptr : rt.defaults.data();
    const double* none = nullptr;
    for (int k = 0; k < kStates; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        check_state(m, kdl, s, p, raw_dh.get());
        if (HasFatalFailure()) return;
        const MatrixXd wrenches = random_wrenches(m, e);
        if (k % 4 == 0) check_kinematics(m, kdl, s, wrenches, p);
        const bool invertible = well_conditioned(m, s.q);
        if (HasFatalFailure()) return;
        // forward_dynamics(inverse_dynamics(qdd)) = qdd.
        if (invertible) {
            const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, p);
            ASSERT_LT(rel_err(rt.forward_dynamics(s.q, s.qd, tau, p), s.qdd), 1e-8) << "forward(inverse(qdd))";
        }
        // The baked build agrees with the runtime-parameter build.
        const VectorXd &q = s.q, &qd = s.qd, &qdd = s.qdd;
        ASSERT_LT(rel_err(bk.inverse_dynamics(q, qd, qdd, none), rt.inverse_dynamics(q, qd, qdd, p)), 1e-11);
        ASSERT_LT(rel_err(bk.mass_matrix(q, none), rt.mass_matrix(q, p)), 1e-11);
        ASSERT_LT(rel_err(bk.gravity(q, none), rt.gravity(q, p)), 1e-11);
        ASSERT_LT(rel_err(bk.bias(q, qd, none), rt.bias(q, qd, p)), 1e-11);
        ASSERT_LT(rel_err(bk.coriolis(q, qd, none), rt.coriolis(q, qd, p)), 1e-11);
        ASSERT_LT(rel_err(bk.kinetic_energy(q, qd, none), rt.kinetic_energy(q, qd, p)), 1e-11);
        ASSERT_LT(rel_err(bk.potential_energy(q, none), rt.potential_energy(q, p)), 1e-11);
        ASSERT_LT(rel_err(bk.inverse_dynamics_wrenches(q, qd, qdd, wrenches, none),
                          rt.inverse_dynamics_wrenches(q, qd, qdd, wrenches, p)), 1e-11);
        ASSERT_LT(rel_err(bk.center_of_mass(q, none), rt.center_of_mass(q, p)), 1e-11);
        const std::vector<Eigen::Matrix4d> bk_poses = bk.frame_poses(q, none), rt_poses = rt.frame_poses(q, p);
        const std::vector<MatrixXd> bk_jacobians = bk.frame_jacobians(q, none), rt_jacobians = rt.frame_jacobians(q, p);
        for (int f = 0; f < static_cast<int>(rt.frame_names.size()); ++f) {
            const size_t k = static_cast<size_t>(f);
            ASSERT_LT(rel_err(MatrixXd(bk_poses[k]), MatrixXd(rt_poses[k])), 1e-11) << "frame_poses, baked";
            ASSERT_LT(rel_err(bk_jacobians[k], rt_jacobians[k]), 1e-11) << "frame_jacobians, baked";
            ASSERT_LT(rel_err(MatrixXd(bk.frame_pose(f, q, none)), MatrixXd(rt.frame_pose(f, q, p))), 1e-11);
            ASSERT_LT(rel_err(bk.frame_jacobian(f, q, none), rt.frame_jacobian(f, q, p)), 1e-11);
            ASSERT_LT(rel_err(bk.frame_jacobian_dot_qd(f, q, qd, none), rt.frame_jacobian_dot_qd(f, q, qd, p)), 1e-11);
        }
        if (invertible) {
            const VectorXd tau = bk.inverse_dynamics(q, qd, qdd, none);
            ASSERT_LT(rel_err(bk.forward_dynamics(q, qd, tau, none), s.qdd), 1e-8);
        }
    }
}

// The runtime Parameters really are used: perturbed values, the same perturbation
// in the references.
TEST(CppEmitterCheck, AgreesWithReferencesAtOtherParameters) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    std::mt19937 e(77u);
    std::map<std::string, double> values;
    std::vector<double> raw;
    for (const auto& par : model.parameters) {
        const double v = par.value.value_or(0.0) * t::uniform(e, 0.9, 1.1);
        values[par.name] = v;
        raw.push_back(v);
    }
    if (!raw.empty()) {
        ASSERT_EQ(t::runtime_header().parameter_bytes, raw.size() * sizeof(double)) << "one double per parameter, model order";
    }
    const t::NumericModel m(model, values);
    const t::KdlOracle kdl(m);
    const auto raw_dh = raw_dh_oracle(model, m);
    for (int k = 0; k < kStates / 10; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        check_state(m, kdl, s, raw.empty() ? nullptr : raw.data(), raw_dh.get());
        if (HasFatalFailure()) return;
        check_kinematics(m, kdl, s, random_wrenches(m, e), raw.empty() ? nullptr : raw.data());
        if (HasFatalFailure()) return;
    }
}

// The function templates in other scalar types agree with the double functions:
// float to float precision; Boost.Interval encloses the double values in narrow
// intervals; Eigen's AutoDiffScalar, seeded on q and qd, has the double values and
// derivatives equal to central differences of the double functions.
TEST(CppEmitterCheck, ScalarTemplatesAgreeWithDouble) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    const t::NumericModel m(model);
    const t::GeneratedFunctions& rt = t::runtime_header();
    if (!rt.in_double) GTEST_SKIP() << "scalar types are checked on the models of EOMGEN_SCALAR_CHECKS (tests/CMakeLists.txt)";
    const int n = rt.dof;
    const int frames = static_cast<int>(rt.frame_names.size());
    const t::OutputsLayout at{n, frames, rt.n_links};
    struct Block {
        const char* name;
        int first, size;
    };
    std::vector<Block> blocks = {{"M", at.M(), n * n},
                                 {"C", at.C(), n * n},
                                 {"H", at.H(), n},
                                 {"G", at.G(), n},
                                 {"tau", at.tau(), n},
                                 {"qdd", at.qdd(), n},
                                 {"T", at.T(), 1},
                                 {"V", at.V(), 1},
                                 {"dtau_dq", at.dtau_dq(), n * n},
                                 {"dtau_dqd", at.dtau_dqd(), n * n},
                                 {"dqdd_dq", at.dqdd_dq(), n * n},
                                 {"dqdd_dqd", at.dqdd_dqd(), n * n},
                                 {"dqdd_dtau", at.dqdd_dtau(), n * n},
                                 {"tau with wrenches", at.tau_wrenches(), n}};
    for (int k = 0; k < frames; ++k) {
        blocks.push_back({"frame_pose", at.poses() + 16 * k, 16});
        blocks.push_back({"frame_jacobian", at.jacobians() + 6 * n * k, 6 * n});
        blocks.push_back({"frame_jacobian_dot_qd", at.jdot_qd() + 6 * k, 6});
        blocks.push_back({"frame_poses", at.all_poses() + 16 * k, 16});
        blocks.push_back({"frame_jacobians", at.all_jacobians() + 6 * n * k, 6 * n});
    }
    double mass = 0;
    for (const auto& l : m.links) mass += l.mass;
    if (mass > 0) blocks.push_back({"center_of_mass", at.com(), 3});  // NaN without mass
    std::mt19937 e(4242u);
    for (int k = 0; k < kStates / 20; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        const bool invertible = well_conditioned(m, s.q);
        const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, rt.defaults.empty() ? nullptr : rt.defaults.data());
        const VectorXd d = rt.in_double(s.q, s.qd, s.qdd, tau);
        ASSERT_EQ(d.size(), at.size());
        const VectorXd f = rt.in_float(s.q, s.qd, s.qdd, tau);
        const MatrixXd iv = rt.in_interval(s.q, s.qd, s.qdd, tau);
        const MatrixXd ad = rt.in_autodiff(s.q, s.qd, s.qdd, tau);
        // Central differences of the double functions by q and qd.
        MatrixXd fd(at.size(), 2 * n);
        for (int j = 0; j < 2 * n; ++j) {
            const double x = j < n ? s.q[j] : s.qd[j - n];
            const double h = 1e-6 * std::max(1.0, std::abs(x));
            State plus = s, minus = s;
            (j < n ? plus.q[j] : plus.qd[j - n]) += h;
            (j < n ? minus.q[j] : minus.qd[j - n]) -= h;
            fd.col(j) = (rt.in_double(plus.q, plus.qd, plus.qdd, tau) - rt.in_double(minus.q, minus.qd, minus.qdd, tau)) /
                        (2 * h);
        }
        for (const Block& b : blocks) {
            SCOPED_TRACE(b.name);
            const bool forward = b.first == at.qdd() || b.first >= at.dqdd_dq();
            if (forward && !invertible) continue;
            const VectorXd ref = d.segment(b.first, b.size);
            // float: its rounding (2^-24) amplified by the cancellations of the
            // sums; forward dynamics also by M's condition.
            ASSERT_LT(rel_err(f.segment(b.first, b.size), ref), 2e-4) << "float";
            // The intervals take their sines and cosines from std::sin and std::cos
            // (Boost.Interval trusts them to be exact), the double code from
            // detail::sincos, within 3 ulp of the exact values: the double result lies
            // in the interval up to a few units of rounding.
            const double slack = 1e-14 * std::max(1.0, ref.norm());
            for (int i = b.first; i < b.first + b.size; ++i) {
                ASSERT_LE(iv(i, 0) - slack, d[i]) << "interval lower bound, entry " << i - b.first;
                ASSERT_GE(iv(i, 1) + slack, d[i]) << "interval upper bound, entry " << i - b.first;
                // Intervals widen at each step of the Cholesky elimination and of M^-1 by
                // about M's condition (interval arithmetic's dependency problem): a 7-joint
                // CAD chain reaches 1e-3; elsewhere 1e-8. The enclosure is checked above.
                ASSERT_LE(iv(i, 1) - iv(i, 0), (forward ? 1e-2 : 1e-8) * std::max(1.0, ref.norm())) << "interval width";
            }
            // Not bit for bit: the double code takes its sines and cosines from
            // detail::sincos's own polynomials (within 3 ulp), AutoDiffScalar from std::sin
            // and std::cos; and Eigen's LLT may order its sums otherwise.
            const double value_tol = 1e-12;
            ASSERT_LE(rel_err(ad.col(0).segment(b.first, b.size), ref), value_tol) << "AutoDiffScalar value";
            const MatrixXd dad = ad.block(b.first, 1, b.size, 2 * n);
            ASSERT_LT(rel_err(dad, fd.middleRows(b.first, b.size)), 1e-6) << "AutoDiffScalar derivatives vs central differences";
        }
    }
}

// Every double function's outputs at one state through the double overloads, in the
// layout of OutputsLayout (as GeneratedFunctions::in_double gives the templates').
VectorXd double_api_outputs(const t::GeneratedFunctions& g, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd,
                            const VectorXd& tau) {
    const int n = g.dof;
    const int frames = static_cast<int>(g.frame_names.size());
    const t::OutputsLayout at{n, frames, g.n_links};
    const double* p = g.defaults.empty() ? nullptr : g.defaults.data();
    VectorXd out = VectorXd::Zero(at.size());
    const auto put = [&](int first, const MatrixXd& A) { out.segment(first, A.size()) = A.reshaped(); };
    put(at.M(), g.mass_matrix(q, p));
    put(at.C(), g.coriolis(q, qd, p));
    out.segment(at.H(), n) = g.bias(q, qd, p);
    out.segment(at.G(), n) = g.gravity(q, p);
    out.segment(at.tau(), n) = g.inverse_dynamics(q, qd, qdd, p);
    out.segment(at.qdd(), n) = g.forward_dynamics(q, qd, tau, p);
    out[at.T()] = g.kinetic_energy(q, qd, p);
    out[at.V()] = g.potential_energy(q, p);
    MatrixXd A, B, D;
    g.inverse_dynamics_derivatives(q, qd, qdd, p, A, B);
    put(at.dtau_dq(), A);
    put(at.dtau_dqd(), B);
    g.forward_dynamics_derivatives(q, qd, tau, p, A, B, D);
    put(at.dqdd_dq(), A);
    put(at.dqdd_dqd(), B);
    put(at.dqdd_dtau(), D);
    const std::vector<Eigen::Matrix4d> all_X = g.frame_poses(q, p);
    const std::vector<MatrixXd> all_J = g.frame_jacobians(q, p);
    for (int k = 0; k < frames; ++k) {
        put(at.poses() + 16 * k, g.frame_pose(k, q, p));
        put(at.jacobians() + 6 * n * k, g.frame_jacobian(k, q, p));
        out.segment(at.jdot_qd() + 6 * k, 6) = g.frame_jacobian_dot_qd(k, q, qd, p);
        put(at.all_poses() + 16 * k, all_X[static_cast<size_t>(k)]);
        put(at.all_jacobians() + 6 * n * k, all_J[static_cast<size_t>(k)]);
    }
    out.segment(at.com(), 3) = g.center_of_mass(q, p);
    MatrixXd wrenches(6, g.n_links);
    for (int c = 0; c < g.n_links; ++c)
        for (int r = 0; r < 6; ++r) wrenches(r, c) = t::test_wrench(r, c);
    out.segment(at.tau_wrenches(), n) = g.inverse_dynamics_wrenches(q, qd, qdd, wrenches, p);
    return out;
}

// The double overloads are the templates at double: the same code where they call the
// template, and where they run its AVX2 and FMA variant (x86-64 code compiled for
// generic x86-64, on a processor with both), the same up to the roundings that fused
// multiply-adds save: within a few units in the last place of each function's
// largest entry, amplified by M's condition where M is solved.
TEST(CppEmitterCheck, DoubleOverloadsAreTheTemplatesAtDouble) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    const t::NumericModel m(model);
    const t::GeneratedFunctions& rt = t::runtime_header();
    if (!rt.in_double) GTEST_SKIP() << "the templates are instantiated on the models of EOMGEN_SCALAR_CHECKS (tests/CMakeLists.txt)";
    const int n = rt.dof;
    const t::OutputsLayout at{n, static_cast<int>(rt.frame_names.size()), rt.n_links};
    RecordProperty("dispatches_to_avx2", rt.dispatches_to_avx2 ? "yes" : "no");
    std::mt19937 e(777u);
    int differing = 0;
    for (int k = 0; k < kStates / 20; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, rt.defaults.empty() ? nullptr : rt.defaults.data());
        const VectorXd api = double_api_outputs(rt, s.q, s.qd, s.qdd, tau);
        const VectorXd d = rt.in_double(s.q, s.qd, s.qdd, tau);
        ASSERT_EQ(api.size(), d.size());
        if (!rt.dispatches_to_avx2) {
            for (int i = 0; i < d.size(); ++i) {
                if (std::isnan(api[i]) && std::isnan(d[i])) continue;
                ASSERT_EQ(api[i], d[i]) << "entry " << i;
            }
            continue;
        }
        const bool invertible = well_conditioned(m, s.q);
        const auto block = [&](const char* name, int first, int size, double tol) {
            SCOPED_TRACE(name);
            ASSERT_LE(rel_err(api.segment(first, size), d.segment(first, size)), tol);
        };
        block("up to forward dynamics", at.M(), at.qdd(), 1e-13);
        block("energies and inverse dynamics derivatives", at.T(), at.dqdd_dq() - at.T(), 1e-13);
        if (invertible) block("forward dynamics", at.qdd(), n, 1e-10);
        if (invertible) block("forward dynamics derivatives", at.dqdd_dq(), at.poses() - at.dqdd_dq(), 1e-10);
        // Poses, Jacobians and J̇q̇; the centre of mass is NaN without mass.
        block("kinematics", at.poses(), at.com() - at.poses(), 1e-13);
        if (std::isfinite(d[at.com()])) block("centre of mass", at.com(), 3, 1e-13);
        block("kinematics of every frame at once and tau with wrenches", at.tau_wrenches(), at.size() - at.tau_wrenches(), 1e-13);
        for (int i = 0; i < d.size(); ++i) differing += api[i] != d[i] && !(std::isnan(api[i]) && std::isnan(d[i]));
    }
    // (At -O1 and -O0, GCC forms no fused multiply-adds: the bits may then all agree.)
    RecordProperty("entries_differing_in_rounding", differing);
}

// The generated derivatives: ∂tau/∂q, ∂tau/∂qd equal the derivatives that
// AutoDiffScalar takes through inverse_dynamics, and central differences of the
// generated tau; ∂qdd/∂q, ∂qdd/∂qd those of forward_dynamics, ∂qdd/∂tau = M^-1.
TEST(CppEmitterCheck, DerivativesAgreeWithAutoDiffAndCentralDifferences) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    const t::NumericModel m(model);
    const t::GeneratedFunctions& rt = t::runtime_header();
    const int n = rt.dof;
    const t::OutputsLayout at{n, static_cast<int>(rt.frame_names.size()), rt.n_links};
    const double* p = rt.defaults.empty() ? nullptr : rt.defaults.data();
    std::mt19937 e(515u);
    // The ad columns of one output block, as an n x n matrix (by q) and (by qd).
    const auto by = [n](const MatrixXd& ad, int first, int from) { return MatrixXd(ad.block(first, 1 + from, n, n)); };
    for (int k = 0; k < kStates / 10; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        MatrixXd dtau_dq, dtau_dqd;
        rt.inverse_dynamics_derivatives(s.q, s.qd, s.qdd, p, dtau_dq, dtau_dqd);
        const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, p);
        // AutoDiffScalar where the checker has the scalar types (EOMGEN_SCALAR_CHECKS).
        const MatrixXd ad = rt.in_autodiff ? rt.in_autodiff(s.q, s.qd, s.qdd, tau) : MatrixXd();
        if (rt.in_autodiff) {
            ASSERT_LT(rel_err(dtau_dq, by(ad, at.tau(), 0)), 1e-9) << "dtau/dq vs AutoDiffScalar";
            ASSERT_LT(rel_err(dtau_dqd, by(ad, at.tau(), n)), 1e-9) << "dtau/dqd vs AutoDiffScalar";
        }
        MatrixXd cd_q(n, n), cd_qd(n, n);
        for (int j = 0; j < n; ++j) {
            const double hq = 1e-6 * std::max(1.0, std::abs(s.q[j])), hqd = 1e-6 * std::max(1.0, std::abs(s.qd[j]));
            VectorXd up = s.q, down = s.q;
            up[j] += hq;
            down[j] -= hq;
            cd_q.col(j) = (rt.inverse_dynamics(up, s.qd, s.qdd, p) - rt.inverse_dynamics(down, s.qd, s.qdd, p)) / (2 * hq);
            up = s.qd;
            down = s.qd;
            up[j] += hqd;
            down[j] -= hqd;
            cd_qd.col(j) = (rt.inverse_dynamics(s.q, up, s.qdd, p) - rt.inverse_dynamics(s.q, down, s.qdd, p)) / (2 * hqd);
        }
        ASSERT_LT(rel_err(dtau_dq, cd_q), 1e-6) << "dtau/dq vs central differences";
        ASSERT_LT(rel_err(dtau_dqd, cd_qd), 1e-6) << "dtau/dqd vs central differences";
        if (!well_conditioned(m, s.q)) continue;
        MatrixXd dqdd_dq, dqdd_dqd, dqdd_dtau;
        rt.forward_dynamics_derivatives(s.q, s.qd, tau, p, dqdd_dq, dqdd_dqd, dqdd_dtau);
        if (rt.in_autodiff) {
            ASSERT_LT(rel_err(dqdd_dq, by(ad, at.qdd(), 0)), 1e-9) << "dqdd/dq vs AutoDiffScalar";
            ASSERT_LT(rel_err(dqdd_dqd, by(ad, at.qdd(), n)), 1e-9) << "dqdd/dqd vs AutoDiffScalar";
        }
        ASSERT_LT(rel_err(rt.mass_matrix(s.q, p) * dqdd_dtau, MatrixXd::Identity(n, n)), 1e-9) << "M dqdd/dtau = 1";
        MatrixXd cd_tau(n, n);
        for (int j = 0; j < n; ++j) {
            const VectorXd u = VectorXd::Unit(n, j);
            const double hq = 1e-6 * std::max(1.0, std::abs(s.q[j])), hqd = 1e-6 * std::max(1.0, std::abs(s.qd[j])),
                         htau = 1e-6 * std::max(1.0, std::abs(tau[j]));
            cd_q.col(j) = (rt.forward_dynamics(s.q + hq * u, s.qd, tau, p) - rt.forward_dynamics(s.q - hq * u, s.qd, tau, p)) /
                          (2 * hq);
            cd_qd.col(j) =
                (rt.forward_dynamics(s.q, s.qd + hqd * u, tau, p) - rt.forward_dynamics(s.q, s.qd - hqd * u, tau, p)) /
                (2 * hqd);
            cd_tau.col(j) =
                (rt.forward_dynamics(s.q, s.qd, tau + htau * u, p) - rt.forward_dynamics(s.q, s.qd, tau - htau * u, p)) /
                (2 * htau);
        }
        ASSERT_LT(rel_err(dqdd_dq, cd_q), 1e-6) << "dqdd/dq vs central differences";
        ASSERT_LT(rel_err(dqdd_dqd, cd_qd), 1e-6) << "dqdd/dqd vs central differences";
        ASSERT_LT(rel_err(dqdd_dtau, cd_tau), 1e-6) << "dqdd/dtau vs central differences";
    }
}

}  // namespace

namespace {

// The value of standard parameter `name` (m3, mcx3, Ixy3, Ia3, fv3, fc3, k3: the
// 1-based link number last) from the numeric model: m, m c and the tensor about the
// link frame's origin, I_c + m (|c|^2 E - c c'), tensor elements as the model writes
// them; the rotor's r^2 J_m, the viscous damping plus friction, the Coulomb
// coefficient, the spring stiffness.
double standard_parameter_value(const t::NumericModel& m, const std::string& name) {
    size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    const std::string kind = name.substr(0, digits);
    const int link = std::stoi(name.substr(digits)) - 1;
    const t::NumericLink& l = m.links.at(static_cast<size_t>(link));
    const Eigen::Matrix3d I_o = l.inertia + l.mass * (l.com.squaredNorm() * Eigen::Matrix3d::Identity() - l.com * l.com.transpose());
    const std::map<std::string, double> values = {
        {"m", l.mass}, {"mcx", l.mass * l.com.x()}, {"mcy", l.mass * l.com.y()}, {"mcz", l.mass * l.com.z()},
        {"Ixx", I_o(0, 0)}, {"Ixy", I_o(0, 1)}, {"Ixz", I_o(0, 2)}, {"Iyy", I_o(1, 1)}, {"Iyz", I_o(1, 2)},
        {"Izz", I_o(2, 2)}, {"Ia", l.gear_ratio * l.gear_ratio * l.rotor_inertia},
        {"fv", l.damping + l.friction_viscous}, {"fc", l.friction_coulomb}, {"k", l.spring_stiffness}};
    return values.at(kind);
}

// The regressor functions: the standard parameters equal the numeric model's;
// regressor * standard_parameters and base_regressor * base_parameters equal
// inverse_dynamics (itself checked against KDL and the numeric Newton-Euler) at
// perturbed parameters and in the baked header; the base regressor's columns are
// columns of the regressor, and there are as many as the rank of the regressor
// stacked over random states.
TEST(CppEmitterCheck, RegressorReproducesInverseDynamics) {
    if (!t::runtime_header().regressor) GTEST_SKIP() << "headers generated without --regressor (tests/CMakeLists.txt)";
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    std::mt19937 e(4099u);
    std::map<std::string, double> values;
    std::vector<double> raw;
    for (const auto& par : model.parameters) {
        const double v = par.value.value_or(0.0) * t::uniform(e, 0.9, 1.1);
        values[par.name] = v;
        raw.push_back(v);
    }
    const t::NumericModel m(model, values);
    const t::GeneratedFunctions& rt = t::runtime_header();
    const t::GeneratedFunctions& bk = t::baked_header();
    const double* p = raw.empty() ? nullptr : raw.data();
    const double* none = nullptr;
    const int n_standard = static_cast<int>(rt.standard_parameter_names.size());
    const int n_base = static_cast<int>(rt.base_parameter_expressions.size());
    ASSERT_GE(n_standard, 10 * static_cast<int>(m.links.size()));
    ASSERT_EQ(bk.standard_parameter_names, rt.standard_parameter_names);
    ASSERT_EQ(static_cast<int>(bk.base_parameter_expressions.size()), n_base);
    ASSERT_GT(n_base, 0);
    ASSERT_LE(n_base, n_standard);

    // pi, name by name, at the perturbed parameters and (baked) at the defaults.
    const t::NumericModel defaults(model);
    const VectorXd pi = rt.standard_parameters(p), pi_baked = bk.standard_parameters(none);
    ASSERT_EQ(pi.size(), n_standard);
    for (int c = 0; c < n_standard; ++c) {
        const std::string& name = rt.standard_parameter_names[static_cast<size_t>(c)];
        if (c < 10 * static_cast<int>(m.links.size())) {
            static const char* const kinds[10] = {"m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
            EXPECT_EQ(name, kinds[c % 10] + std::to_string(c / 10 + 1)) << "per link in file order";
        }
        const double expected = standard_parameter_value(m, name);
        EXPECT_NEAR(pi[c], expected, 1e-12 * (1 + std::abs(expected))) << name;
        const double expected_default = standard_parameter_value(defaults, name);
        EXPECT_NEAR(pi_baked[c], expected_default, 1e-12 * (1 + std::abs(expected_default))) << name << " (baked)";
    }
    const VectorXd pi_base = rt.base_parameters(p), pi_base_baked = bk.base_parameters(none);

    const int states = std::max(40, 3 * n_standard / std::max(1, m.dof()) + 10);
    MatrixXd stacked(states * m.dof(), n_standard);
    for (int k = 0; k < states; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        const VectorXd tau = rt.inverse_dynamics(s.q, s.qd, s.qdd, p);
        const MatrixXd Y = rt.regressor(s.q, s.qd, s.qdd, p), Y_base = rt.base_regressor(s.q, s.qd, s.qdd, p);
        ASSERT_LT(rel_err(VectorXd(Y * pi), tau), kTol) << "Y pi = tau";
        ASSERT_LT(rel_err(VectorXd(Y_base * pi_base), tau), kTol) << "Y_base pi_base = tau";
        const VectorXd tau_baked = bk.inverse_dynamics(s.q, s.qd, s.qdd, none);
        ASSERT_LT(rel_err(VectorXd(bk.regressor(s.q, s.qd, s.qdd, none) * pi_baked), tau_baked), kTol) << "baked";
        ASSERT_LT(rel_err(VectorXd(bk.base_regressor(s.q, s.qd, s.qdd, none) * pi_base_baked), tau_baked), kTol)
            << "baked base";
        stacked.middleRows(k * m.dof(), m.dof()) = Y;
        // The adaptive-control form: M qdd_r + C(q, qd) qd_r + G + D(qd), D = tau(q, qd, 0) - H - G,
        // from the header's own M, C (Christoffel) and G; Y at qd_r = qd, qdd_r = qdd.
        const State r = random_state(m, e);
        const VectorXd D = rt.inverse_dynamics(s.q, s.qd, VectorXd::Zero(m.dof()), p) - rt.bias(s.q, s.qd, p) -
                           rt.gravity(s.q, p);
        const VectorXd adaptive_tau = rt.mass_matrix(s.q, p) * r.qdd + rt.coriolis(s.q, s.qd, p) * r.qd +
                                      rt.gravity(s.q, p) + D;
        ASSERT_LT(rel_err(VectorXd(rt.adaptive_regressor(s.q, s.qd, r.qd, r.qdd, p) * pi), adaptive_tau), kTol)
            << "Y_r pi = M qdd_r + C qd_r + G + D";
        ASSERT_LT(rel_err(VectorXd(rt.adaptive_base_regressor(s.q, s.qd, r.qd, r.qdd, p) * pi_base), adaptive_tau), kTol)
            << "Y_r,base pi_base";
        ASSERT_LT(rel_err(rt.adaptive_regressor(s.q, s.qd, s.qd, s.qdd, p), Y), kTol) << "Y_r(qd, qdd) = Y";
        const VectorXd D_baked = bk.inverse_dynamics(s.q, s.qd, VectorXd::Zero(m.dof()), none) -
                                 bk.bias(s.q, s.qd, none) - bk.gravity(s.q, none);
        ASSERT_LT(rel_err(VectorXd(bk.adaptive_base_regressor(s.q, s.qd, r.qd, r.qdd, none) * pi_base_baked),
                          VectorXd(bk.mass_matrix(s.q, none) * r.qdd + bk.coriolis(s.q, s.qd, none) * r.qd +
                                   bk.gravity(s.q, none) + D_baked)), kTol)
            << "baked adaptive form";
        if (k == 0) {  // every column of Y_base is a column of Y
            for (int b = 0; b < n_base; ++b) {
                bool found = false;
                for (int c = 0; c < n_standard && !found; ++c)
                    found = (Y.col(c) - Y_base.col(b)).norm() <= 1e-12 * (1 + Y_base.col(b).norm());
                EXPECT_TRUE(found) << "base column " << b << " (" << rt.base_parameter_expressions[static_cast<size_t>(b)]
                                   << ") is no column of the regressor";
            }
        }
    }
    // The rank, columns scaled to unit norm (the parameters' units differ); a column
    // below 1e-10 of the largest is zero, as the base-parameter step takes it (a
    // product with cos(1.5707963268) = -5.1e-12 has no effect worth identifying).
    double largest = 0;
    for (int c = 0; c < n_standard; ++c) largest = eomgen::test::worst_of(largest, stacked.col(c).norm());
    for (int c = 0; c < n_standard; ++c) {
        const double norm = stacked.col(c).norm();
        if (norm > 1e-10 * largest) stacked.col(c) /= norm;
        else stacked.col(c).setZero();
    }
    const Eigen::JacobiSVD<MatrixXd> svd(stacked);
    const VectorXd sv = svd.singularValues();
    int rank = 0;
    for (int i = 0; i < sv.size(); ++i) rank += sv[i] > 1e-9 * sv[0];
    EXPECT_EQ(rank, n_base) << "the number of base parameters is the rank of the stacked regressor; singular values "
                            << sv.transpose();
}

// Hand-checked on the planar 3R arm (L_i = m_i = 1, g = 9.81 along -y): link 3's frame
// sits at the end of link 2, so its Jacobian's first two columns are the planar 2R
// arm's tip Jacobian [-L1 S1 - L2 S12, -L2 S12; L1 C1 + L2 C12, L2 C12; 0 0; 0 0;
// 0 0; 1 1]; and a force of 1 N along +y at that point, with the arm stretched
// along x at rest, takes J' f = (L1 + L2, L2, 0) = (2, 1, 0) off the gravity torques
// G = 9.81 (0.5 + 1.5 + 2.5, 0.5 + 1.5, 0.5): the sign of the wrench convention, in
// the generated code and in KDL's.
TEST(CppEmitterCheck, HandCheckedPlanarArm) {
    const eomgen::Model model = eomgen::load_model(t::kModelPath);
    if (model.name != "three_link_planar") GTEST_SKIP() << "the planar 3R arm only";
    const t::GeneratedFunctions& rt = t::runtime_header();
    const double* p = rt.defaults.data();
    const double L1 = 1, L2 = 1;
    VectorXd q(3);
    q << 0.3, -1.1, 0.7;
    const double S1 = std::sin(q[0]), C1 = std::cos(q[0]), S12 = std::sin(q[0] + q[1]), C12 = std::cos(q[0] + q[1]);
    MatrixXd J2(6, 2);
    J2 << -L1 * S1 - L2 * S12, -L2 * S12, L1 * C1 + L2 * C12, L2 * C12, 0, 0, 0, 0, 0, 0, 1, 1;
    const MatrixXd J = rt.frame_jacobian(2, q, p);
    EXPECT_LT((J.leftCols(2) - J2).norm(), 1e-14) << J;
    EXPECT_LT((J.col(2) - (VectorXd(6) << 0, 0, 0, 0, 0, 1).finished()).norm(), 1e-14) << J;
    // The tip frame at the end of link 3.
    ASSERT_EQ(rt.frame_names.back(), "tip");
    const Eigen::Matrix4d X = rt.frame_pose(3, q, p);
    EXPECT_NEAR(X(0, 3), C1 + C12 + std::cos(q.sum()), 1e-14);
    EXPECT_NEAR(X(1, 3), S1 + S12 + std::sin(q.sum()), 1e-14);

    const VectorXd zero = VectorXd::Zero(3);
    MatrixXd f = MatrixXd::Zero(6, 3);
    f(1, 2) = 1;  // +y on link 3, at its frame's origin
    VectorXd expected(3);
    expected << 9.81 * 4.5 - 2, 9.81 * 2 - 1, 9.81 * 0.5;
    EXPECT_LT((rt.inverse_dynamics_wrenches(zero, zero, zero, f, p) - expected).norm(), 1e-12);
    const t::NumericModel m(model);
    const t::KdlOracle kdl(m);
    EXPECT_LT((kdl.inverse_dynamics(zero, zero, zero, f) - expected).norm(), 1e-12) << "KDL, the same wrench";
}

}  // namespace
