// callgrind_driver MODEL FUNCTION N: calls one function N times, so that
// `valgrind --tool=callgrind` counts its instructions (per call: the difference
// between N = 1001 and N = 1 runs, divided by 1000).
// MODEL: puma560 | kuka_iiwa7; FUNCTION: tau | M | G | fd | J | kdl_tau | kdl_M | kdl_G
// (J: frame_jacobian of every link, one call per link).
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "kuka_iiwa7.hpp"
#include "model/model.hpp"
#include "puma560.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"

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
    const unsigned dof = chain.getNrOfJoints();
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
    }
    return sum;
}

template <class NS_Vector, class Tau, class Mass, class Grav, class Fd, class Jac>
double run(const std::string& what, long n, Tau tau, Mass mass, Grav grav, Fd fd, int links, Jac jac) {
    if (what == "J")
        return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) {
            double s = 0;
            for (int k = 0; k < links; ++k) s += jac(k, q)(0, 0);
            return s;
        });
    if (what == "tau") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return tau(q, qd, qdd)[0]; });
    if (what == "M") return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return mass(q)(0, 0); });
    if (what == "G") return run_generated<NS_Vector>(n, [&](auto& q, auto&, auto&) { return grav(q)[0]; });
    if (what == "fd") return run_generated<NS_Vector>(n, [&](auto& q, auto& qd, auto& qdd) { return fd(q, qd, qdd)[0]; });
    return 0;
}

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: callgrind_driver puma560|kuka_iiwa7 tau|M|G|fd|J|kdl_tau|kdl_M|kdl_G N\n";
        return 2;
    }
    const std::string model = argv[1], what = argv[2];
    const long n = std::atol(argv[3]);
    double r = 0;
    if (what.rfind("kdl_", 0) == 0) {
        r = run_kdl(model, what, n);
    } else if (model == "puma560") {
        namespace e = eom::puma560;
        r = run<e::Vector>(what, n, [](auto& q, auto& qd, auto& qdd) { return e::inverse_dynamics(q, qd, qdd); },
                           [](auto& q) { return e::mass_matrix(q); }, [](auto& q) { return e::gravity(q); },
                           [](auto& q, auto& qd, auto& t) { return e::forward_dynamics(q, qd, t); }, e::n_links,
                           [](int k, auto& q) { return e::frame_jacobian(k, q); });
    } else {
        namespace e = eom::kuka_iiwa7;
        r = run<e::Vector>(what, n, [](auto& q, auto& qd, auto& qdd) { return e::inverse_dynamics(q, qd, qdd); },
                           [](auto& q) { return e::mass_matrix(q); }, [](auto& q) { return e::gravity(q); },
                           [](auto& q, auto& qd, auto& t) { return e::forward_dynamics(q, qd, t); }, e::n_links,
                           [](int k, auto& q) { return e::frame_jacobian(k, q); });
    }
    std::cout << r << "\n";
    return 0;
}
