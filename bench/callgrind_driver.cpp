// callgrind_driver MODEL FUNCTION N: calls one function N times, so that
// `valgrind --tool=callgrind` counts its instructions (per call: the difference
// between N = 1001 and N = 1 runs, divided by 1000).
// MODEL: puma560 | kuka_iiwa7; FUNCTION: tau | M | G | fd | dtau (inverse_dynamics_derivatives) |
// dfd (forward_dynamics_derivatives) | J (frame_jacobian of every link, one call per link) |
// J_all (frame_jacobians: every frame at once) | X_all (frame_poses) | J_read, J_all_read (as J
// and J_all, every entry then summed) | Y (regressor) | Yb (base_regressor) | kdl_tau | kdl_M |
// kdl_G | kdl_J (ChainJntToJacSolver for every link). A result is read whole (one entry would
// let the compiler drop the code of the others): summed, or, for the kinematics, escaped (an
// empty asm statement that may read it, so that every entry is stored and nothing else is counted).
// The inputs are escaped before every call, so that the compiler cannot compute a part of
// the call (the sine of a joint that the loop does not change) once outside the loop.
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "kuka_iiwa7.hpp"
#include "model/model.hpp"
#include "puma560.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"

// Makes the compiler store all of `x`, as if something read it.
template <class T>
void escape(const T& x) {
    asm volatile("" : : "g"(&x) : "memory");
}

template <class Vector, class F>
double run_generated(long n, F f) {
    Vector q, qd, qdd;
    for (int i = 0; i < q.size(); ++i) {
        q[i] = 0.3 * i - 1;
        qd[i] = 0.5 - 0.1 * i;
        qdd[i] = 0.2 * i;
    }
    double sum = 0;
    for (long k = 0; k < n; ++k) {
        q[0] += 1e-3;
        // Unknown inputs at every call: nothing of a call (a joint's sine, say) is
        // computed once before the loop.
        escape(q), escape(qd), escape(qdd);
        sum += f(q, qd, qdd);
    }
    return sum;
}

double run_kdl(const std::string& model, const std::string& what, long n) {
    const eomgen::test::NumericModel m(eomgen::load_model(std::string(EOMGEN_MODELS) + "/" + model + ".yaml"));
    const KDL::Chain chain = eomgen::test::kdl_chain(m);
    const KDL::Vector g(m.gravity[0], m.gravity[1], m.gravity[2]);
    KDL::ChainIdSolver_RNE rne(chain, g);
    KDL::ChainDynParam param(chain, g);
    KDL::ChainJntToJacSolver jac(chain);
    const unsigned dof = chain.getNrOfJoints();
    KDL::Jacobian J(dof);
    KDL::JntArray q(dof), qd(dof), qdd(dof), tau(dof);
    KDL::JntSpaceInertiaMatrix M(dof);
    KDL::Wrenches w(chain.getNrOfSegments(), KDL::Wrench::Zero());
    for (unsigned i = 0; i < dof; ++i) {
        q(i) = 0.3 * i - 1;
        qd(i) = 0.5 - 0.1 * i;
        qdd(i) = 0.2 * i;
    }
    double sum = 0;
    for (long k = 0; k < n; ++k) {
        q(0) += 1e-3;
        if (what == "kdl_tau") rne.CartToJnt(q, qd, qdd, w, tau), sum += tau(0);
        if (what == "kdl_M") param.JntToMass(q, M), sum += M(0, 0);
        if (what == "kdl_G") param.JntToGravity(q, tau), sum += tau(0);
        if (what == "kdl_J")  // every link's Jacobian (link l ends at segment 2 l + 2: support/kdl_oracle)
            for (size_t l = 0; l < m.links.size(); ++l)
                jac.JntToJac(q, J, static_cast<int>(2 * l + 2)), sum += J.data.sum();
    }
    return sum;
}

template <class NS_Vector, class Tau, class Mass, class Grav, class Fd, class Dtau, class Dfd, class Jac, class Jall,
          class Xall, class Reg, class BaseReg>
double run(const std::string& what, long n, Tau tau, Mass mass, Grav grav, Fd fd, Dtau dtau, Dfd dfd, int links,
           Jac jac, Jall jac_all, Xall poses_all, Reg reg, BaseReg base_reg) {
    if (what == "Y") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return reg(q, qd, qdd); });
    if (what == "Yb") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return base_reg(q, qd, qdd); });
    if (what == "dtau") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return dtau(q, qd, qdd); });
    if (what == "dfd") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& t) { return dfd(q, qd, t); });
    const bool escaped = what == "J" || what == "J_all";  // (compared once, not in the loop)
    if (what == "J" || what == "J_read")
        return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) {
            double s = 0;
            for (int k = 0; k < links; ++k) {
                const auto J = jac(k, q);
                if (escaped) escape(J), s += J(0, 0);
                else s += J.sum();
            }
            return s;
        });
    if (what == "J_all" || what == "J_all_read")
        return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return jac_all(q, escaped); });
    if (what == "X_all") return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return poses_all(q); });
    if (what == "tau") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return tau(q, qd, qdd)[0]; });
    if (what == "M") return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return mass(q)(0, 0); });
    if (what == "G") return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return grav(q)[0]; });
    if (what == "fd") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return fd(q, qd, qdd)[0]; });
    return 0;
}

// run() over the functions of the generated namespace NS.
#define EOMGEN_RUN_MODEL(NS)                                                                                      \
    run<NS::Vector>(                                                                                              \
        what, n, [](auto& q, auto& qd, auto& qdd) { return NS::inverse_dynamics(q, qd, qdd); },                  \
        [](auto& q) { return NS::mass_matrix(q); }, [](auto& q) { return NS::gravity(q); },                      \
        [](auto& q, auto& qd, auto& t) { return NS::forward_dynamics(q, qd, t); },                               \
        /* every entry read (a single one would let the compiler drop the rest's code) */                        \
        [](auto& q, auto& qd, auto& qdd) {                                                                        \
            NS::Matrix a, b;                                                                                      \
            NS::inverse_dynamics_derivatives(q, qd, qdd, a, b);                                                   \
            return a.sum() + b.sum();                                                                             \
        },                                                                                                        \
        [](auto& q, auto& qd, auto& t) {                                                                          \
            NS::Matrix a, b, c;                                                                                   \
            NS::forward_dynamics_derivatives(q, qd, t, a, b, c);                                                  \
            return a.sum() + b.sum() + c.sum();                                                                   \
        },                                                                                                        \
        NS::n_links, [](int k, auto& q) { return NS::frame_jacobian(k, q); },                                   \
        [](auto& q, bool escaped) {                                                                               \
            NS::FrameJacobians J;                                                                                 \
            NS::frame_jacobians(q, J);                                                                            \
            if (escaped) return escape(J), J[0](0, 0);                                                            \
            double s = 0;                                                                                         \
            for (const auto& j : J) s += j.sum();                                                                 \
            return s;                                                                                             \
        },                                                                                                        \
        [](auto& q) {                                                                                             \
            NS::FramePoses X;                                                                                     \
            NS::frame_poses(q, X);                                                                                \
            escape(X);                                                                                            \
            return X[0](0, 0);                                                                                    \
        },                                                                                                        \
        [](auto& q, auto& qd, auto& qdd) { return NS::regressor(q, qd, qdd).sum(); },                             \
        [](auto& q, auto& qd, auto& qdd) { return NS::base_regressor(q, qd, qdd).sum(); })

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: callgrind_driver puma560|kuka_iiwa7 "
                     "tau|M|G|fd|dtau|dfd|J|J_all|X_all|J_read|J_all_read|Y|Yb|kdl_tau|kdl_M|kdl_G|kdl_J N\n";
        return 2;
    }
    const std::string model = argv[1], what = argv[2];
    const long n = std::atol(argv[3]);
    double r = 0;
    if (what.rfind("kdl_", 0) == 0) {
        r = run_kdl(model, what, n);
    } else if (model == "puma560") {
        r = EOMGEN_RUN_MODEL(eom::puma560);
    } else {
        r = EOMGEN_RUN_MODEL(eom::kuka_iiwa7);
    }
    std::cout << r << "\n";
    return 0;
}
