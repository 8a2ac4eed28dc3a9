// Coupled joints in the generated C++ (docs/generated-api.md): the header of
// tests/coupling/coupled_hand.yaml against the header of full_hand.yaml (the same
// hand with every joint free) reduced by the coupling's Jacobian S, written out here
// by hand: q_all = S q + c, and
//   τ_r = Sᵀ τ,  M_r = Sᵀ M S,  C_r = Sᵀ C S,  G_r = Sᵀ G,  J_r = J S,  J̇q̇ the same,
//   ∂τ_r/∂q = Sᵀ ∂τ/∂q S,  T and V the same; forward dynamics inverts τ_r.
// Built with -Wall -Wextra -Wpedantic -Werror as the shipped models' headers are.
#include <gtest/gtest.h>

#include <random>

#include "coupled.hpp"
#include "coupling/coupled_hand.hpp"
#include "full.hpp"

namespace {

namespace c = eom::coupled;
namespace f = eom::full;

static_assert(c::dof == 4 && f::dof == 8, "the hand's independent and full coordinates");

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / (1 + b.norm()); }

TEST(JointCouplingHeader, FunctionsAreTheFullTreesReducedByTheCoupling) {
    const eomgen::test::CoupledHand s;
    const auto St = s.S.transpose();
    std::mt19937 rng(30);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int n = 0; n < 100; ++n) {
        c::Vector q, qd, qdd;
        for (int i = 0; i < 4; ++i) q(i) = u(rng), qd(i) = u(rng), qdd(i) = u(rng);
        const f::Vector Q = s.S * q + s.c, Qd = s.S * qd, Qdd = s.S * qdd;
        constexpr double tol = 1e-12;
        ASSERT_LT(rel(c::inverse_dynamics(q, qd, qdd), St * f::inverse_dynamics(Q, Qd, Qdd)), tol) << n;
        ASSERT_LT(rel(c::mass_matrix(q), St * f::mass_matrix(Q) * s.S), tol) << n;
        ASSERT_LT(rel(c::coriolis(q, qd), St * f::coriolis(Q, Qd) * s.S), tol) << n;
        ASSERT_LT(rel(c::bias(q, qd), St * f::bias(Q, Qd)), tol) << n;
        ASSERT_LT(rel(c::gravity(q), St * f::gravity(Q)), tol) << n;
        ASSERT_NEAR(c::kinetic_energy(q, qd), f::kinetic_energy(Q, Qd), tol) << n;
        ASSERT_NEAR(c::potential_energy(q), f::potential_energy(Q), tol) << n;
        for (int frame = 0; frame < 8; ++frame) {
            ASSERT_LT(rel(c::frame_pose(frame, q).matrix(), f::frame_pose(frame, Q).matrix()), tol) << frame;
            ASSERT_LT(rel(c::frame_jacobian(frame, q), f::frame_jacobian(frame, Q) * s.S), tol) << frame;
            ASSERT_LT(rel(c::frame_jacobian_dot_qd(frame, q, qd), f::frame_jacobian_dot_qd(frame, Q, Qd)), tol) << frame;
        }
        c::Matrix dq, dqd;
        f::Matrix Dq, Dqd;
        c::inverse_dynamics_derivatives(q, qd, qdd, dq, dqd);
        f::inverse_dynamics_derivatives(Q, Qd, Qdd, Dq, Dqd);
        ASSERT_LT(rel(dq, St * Dq * s.S), 1e-11) << n;
        ASSERT_LT(rel(dqd, St * Dqd * s.S), 1e-11) << n;
        ASSERT_LT(rel(c::forward_dynamics(q, qd, c::inverse_dynamics(q, qd, qdd)), qdd), 1e-10) << n;
    }
}

}  // namespace
