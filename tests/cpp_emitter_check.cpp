// The generated C++ of one model, compiled with -Wall -Wextra -Wpedantic -Werror
// and checked at 1000 random states against the independent references: the
// numeric Newton–Euler of support/numeric_rne and Orocos KDL (support/kdl_oracle).
// Built once per model by tests/CMakeLists.txt (eomgen_cpp_check), with two
// headers of the same model: runtime parameters (eom::check_runtime) and every
// parameter baked (eom::check_baked). EOM_MODEL_PATH names the model file.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <type_traits>
#include <random>

#include "baked.hpp"
#include "model/model.hpp"
#include "runtime.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"
#include "support/numeric_rne.hpp"
#include "support/random_chain.hpp"

namespace {

namespace rt = eom::check_runtime;
namespace bk = eom::check_baked;
namespace t = eomgen::test;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kStates = 1000;
constexpr double kTol = 1e-9;

double rel_err(const MatrixXd& a, const MatrixXd& ref) { return (a - ref).norm() / std::max(1.0, ref.norm()); }
double rel_err(double a, double ref) { return std::abs(a - ref) / std::max(1.0, std::abs(ref)); }

struct State {
    rt::Vector q, qd, qdd;
};

State random_state(const t::NumericModel& m, std::mt19937& e) {
    State s;
    for (int i = 0; i < m.dof(); ++i) {
        const bool prismatic = m.links[m.coordinate_links[i]].type == eomgen::JointType::Prismatic;
        s.q[i] = prismatic ? t::uniform(e, -1.0, 1.0) : t::uniform(e, -M_PI, M_PI);
        s.qd[i] = t::uniform(e, -2.0, 2.0);
        s.qdd[i] = t::uniform(e, -3.0, 3.0);
    }
    return s;
}

// Every generated function against the references at parameters `p` (the numeric
// model `m` evaluated at the same values).
void check_state(const t::NumericModel& m, const t::KdlOracle& kdl, const State& s, const rt::Parameters& p) {
    const VectorXd q = s.q, qd = s.qd, qdd = s.qdd;
    const VectorXd springs = t::spring_forces(m, q), damping = t::damping_forces(m, qd);
    const VectorXd tau = rt::inverse_dynamics(s.q, s.qd, s.qdd, p);
    ASSERT_LT(rel_err(tau, t::inverse_dynamics_full(m, q, qd, qdd)), kTol) << "tau vs numeric Newton-Euler";
    ASSERT_LT(rel_err(tau, kdl.inverse_dynamics(q, qd, qdd) + springs + damping), kTol) << "tau vs KDL";
    const MatrixXd M = rt::mass_matrix(s.q, p);
    ASSERT_LT(rel_err(M, t::mass_matrix(m, q)), kTol) << "M vs numeric";
    ASSERT_LT(rel_err(M, kdl.mass_matrix(q)), kTol) << "M vs KDL";
    const VectorXd G = rt::gravity(s.q, p);
    ASSERT_LT(rel_err(G, t::gravity(m, q) + springs), kTol) << "G vs numeric";
    ASSERT_LT(rel_err(G, kdl.gravity(q) + springs), kTol) << "G vs KDL";
    const VectorXd Cqd = rt::coriolis(s.q, s.qd, p) * s.qd;
    ASSERT_LT(rel_err(Cqd, t::bias(m, q, qd)), kTol) << "C qd vs numeric H";
    ASSERT_LT(rel_err(Cqd, kdl.coriolis(q, qd)), kTol) << "C qd vs KDL";
    ASSERT_LT(rel_err(VectorXd(rt::bias(s.q, s.qd, p)), t::bias(m, q, qd)), kTol) << "H vs numeric";
    ASSERT_LT(rel_err(rt::kinetic_energy(s.q, s.qd, p), t::kinetic_energy(m, q, qd)), kTol) << "T";
    ASSERT_LT(rel_err(rt::potential_energy(s.q, p), t::potential_energy(m, q)), kTol) << "V";
}

TEST(CppEmitterCheck, AgreesWithReferencesAtDefaults) {
    const eomgen::Model model = eomgen::load_model(EOM_MODEL_PATH);
    const t::NumericModel m(model);
    ASSERT_EQ(m.dof(), rt::dof);
    const t::KdlOracle kdl(m);
    std::mt19937 e(20240611u);
    const rt::Parameters p;
    const bk::Parameters none;
    for (int k = 0; k < kStates; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        const State s = random_state(m, e);
        check_state(m, kdl, s, p);
        if (HasFatalFailure()) return;
        // forward_dynamics(inverse_dynamics(qdd)) = qdd.
        if (!m.has_massless_link()) {
            const rt::Vector tau = rt::inverse_dynamics(s.q, s.qd, s.qdd, p);
            ASSERT_LT(rel_err(VectorXd(rt::forward_dynamics(s.q, s.qd, tau, p)), VectorXd(s.qdd)), 1e-8)
                << "forward(inverse(qdd))";
        }
        // The baked build agrees with the runtime-parameter build.
        const bk::Vector q = s.q, qd = s.qd, qdd = s.qdd;
        ASSERT_LT(rel_err(VectorXd(bk::inverse_dynamics(q, qd, qdd, none)), VectorXd(rt::inverse_dynamics(s.q, s.qd, s.qdd, p))), 1e-11);
        ASSERT_LT(rel_err(MatrixXd(bk::mass_matrix(q, none)), MatrixXd(rt::mass_matrix(s.q, p))), 1e-11);
        ASSERT_LT(rel_err(VectorXd(bk::gravity(q, none)), VectorXd(rt::gravity(s.q, p))), 1e-11);
        ASSERT_LT(rel_err(VectorXd(bk::bias(q, qd, none)), VectorXd(rt::bias(s.q, s.qd, p))), 1e-11);
        ASSERT_LT(rel_err(MatrixXd(bk::coriolis(q, qd, none)), MatrixXd(rt::coriolis(s.q, s.qd, p))), 1e-11);
        ASSERT_LT(rel_err(bk::kinetic_energy(q, qd, none), rt::kinetic_energy(s.q, s.qd, p)), 1e-11);
        ASSERT_LT(rel_err(bk::potential_energy(q, none), rt::potential_energy(s.q, p)), 1e-11);
        if (!m.has_massless_link()) {
            const bk::Vector tau = bk::inverse_dynamics(q, qd, qdd, none);
            ASSERT_LT(rel_err(VectorXd(bk::forward_dynamics(q, qd, tau, none)), VectorXd(s.qdd)), 1e-8);
        }
    }
}

// The runtime Parameters really are used: perturbed values, the same perturbation
// in the references.
TEST(CppEmitterCheck, AgreesWithReferencesAtOtherParameters) {
    const eomgen::Model model = eomgen::load_model(EOM_MODEL_PATH);
    std::mt19937 e(77u);
    std::map<std::string, double> values;
    std::vector<double> raw;
    for (const auto& par : model.parameters) {
        const double v = par.value.value_or(0.0) * t::uniform(e, 0.9, 1.1);
        values[par.name] = v;
        raw.push_back(v);
    }
    rt::Parameters p;
    static_assert(std::is_trivially_copyable<rt::Parameters>::value, "Parameters is a plain struct of doubles");
    if (!raw.empty()) {
        ASSERT_EQ(sizeof(rt::Parameters), raw.size() * sizeof(double)) << "one double per parameter, model order";
        std::memcpy(static_cast<void*>(&p), raw.data(), sizeof p);
    }
    const t::NumericModel m(model, values);
    const t::KdlOracle kdl(m);
    for (int k = 0; k < kStates / 10; ++k) {
        SCOPED_TRACE("state " + std::to_string(k));
        check_state(m, kdl, random_state(m, e), p);
        if (HasFatalFailure()) return;
    }
}

}  // namespace
