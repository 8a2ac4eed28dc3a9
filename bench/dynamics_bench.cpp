// Generated dynamics (eomgen --bake non-inertial) against Orocos KDL on the same
// models, in one process: inverse dynamics (KDL ChainIdSolver_RNE), mass matrix,
// gravity (KDL ChainDynParam), forward dynamics, the derivatives of inverse and
// forward dynamics, and every link's Jacobian (frame_jacobians at once, frame_jacobian
// link by link; KDL ChainJntToJacSolver link by link). The double functions run the
// header's AVX2 variant where the processor has AVX2 and FMA; the *_sse2 benchmarks
// call the templates at double, the SSE2 code. Run: build/bench/bench
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "kuka_iiwa7.hpp"
#include "model/model.hpp"
#include "puma560.hpp"
#include "support/kdl_oracle.hpp"
#include "support/numeric_model.hpp"

namespace {

template <class Vector>
Vector random_vector(std::mt19937& e, double range) {
    std::uniform_real_distribution<double> u(-range, range);
    Vector v;
    for (int i = 0; i < v.size(); ++i) v[i] = u(e);
    return v;
}

// KDL on the model file `file`.
struct Kdl {
    explicit Kdl(const std::string& file)
        : numeric(eomgen::load_model(std::string(EOMGEN_MODELS) + "/" + file)),
          chain(eomgen::test::kdl_chain(numeric)),
          gravity(numeric.gravity[0], numeric.gravity[1], numeric.gravity[2]),
          rne(chain, gravity),
          param(chain, gravity),
          jac(chain),
          J(chain.getNrOfJoints()),
          q(chain.getNrOfJoints()), qd(chain.getNrOfJoints()), qdd(chain.getNrOfJoints()),
          tau(chain.getNrOfJoints()), g(chain.getNrOfJoints()), M(chain.getNrOfJoints()),
          wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {
        std::mt19937 e(1);
        for (unsigned i = 0; i < q.rows(); ++i) {
            q(i) = std::uniform_real_distribution<double>(-3, 3)(e);
            qd(i) = 1.0 - 0.1 * i;
            qdd(i) = 0.5 + 0.1 * i;
        }
    }
    eomgen::test::NumericModel numeric;
    KDL::Chain chain;
    KDL::Vector gravity;
    KDL::ChainIdSolver_RNE rne;
    KDL::ChainDynParam param;
    KDL::ChainJntToJacSolver jac;
    KDL::Jacobian J;
    KDL::JntArray q, qd, qdd, tau, g;
    KDL::JntSpaceInertiaMatrix M;
    KDL::Wrenches wrenches;
};

template <class NS>
struct State {
    typename NS::Vector q, qd, qdd, tau;
    typename NS::Parameters p;
    State() {
        std::mt19937 e(1);
        q = random_vector<typename NS::Vector>(e, 3);
        qd = random_vector<typename NS::Vector>(e, 1);
        qdd = random_vector<typename NS::Vector>(e, 1);
        tau = random_vector<typename NS::Vector>(e, 10);
    }
};

struct Puma {
    using Vector = eom::puma560::Vector;
    using Parameters = eom::puma560::Parameters;
};
struct Kuka {
    using Vector = eom::kuka_iiwa7::Vector;
    using Parameters = eom::kuka_iiwa7::Parameters;
};

#define GENERATED_BENCHMARKS(NAME, NS, TAG)                                                      \
    void NAME##_inverse_dynamics(benchmark::State& st) {                                         \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::inverse_dynamics(s.q, s.qd, s.qdd, s.p);                                \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_mass_matrix(benchmark::State& st) {                                              \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::mass_matrix(s.q, s.p);                                                  \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_gravity(benchmark::State& st) {                                                  \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::gravity(s.q, s.p);                                                      \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_forward_dynamics(benchmark::State& st) {                                         \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::forward_dynamics(s.q, s.qd, s.tau, s.p);                                \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_inverse_dynamics_derivatives(benchmark::State& st) {                             \
        State<TAG> s;                                                                            \
        NS::Matrix dq, dqd;                                                                      \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            NS::inverse_dynamics_derivatives(s.q, s.qd, s.qdd, dq, dqd, s.p);                    \
            benchmark::DoNotOptimize(dq);                                                        \
            benchmark::DoNotOptimize(dqd);                                                       \
        }                                                                                        \
    }                                                                                            \
    void NAME##_forward_dynamics_derivatives(benchmark::State& st) {                             \
        State<TAG> s;                                                                            \
        NS::Matrix dq, dqd, dtau;                                                                \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            NS::forward_dynamics_derivatives(s.q, s.qd, s.tau, dq, dqd, dtau, s.p);              \
            benchmark::DoNotOptimize(dq);                                                        \
            benchmark::DoNotOptimize(dqd);                                                       \
            benchmark::DoNotOptimize(dtau);                                                      \
        }                                                                                        \
    }                                                                                            \
    /* the same through the templates at double: the SSE2 code, which the double  */             \
    /* overloads run where the processor lacks AVX2 and FMA (generated-api.md)    */             \
    void NAME##_inverse_dynamics_sse2(benchmark::State& st) {                                    \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::inverse_dynamics<double>(s.q, s.qd, s.qdd, s.p);                        \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_forward_dynamics_sse2(benchmark::State& st) {                                    \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::forward_dynamics<double>(s.q, s.qd, s.tau, s.p);                        \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_inverse_dynamics_derivatives_sse2(benchmark::State& st) {                        \
        State<TAG> s;                                                                            \
        NS::Matrix dq, dqd;                                                                      \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            NS::inverse_dynamics_derivatives<double>(s.q, s.qd, s.qdd, dq, dqd, s.p);            \
            benchmark::DoNotOptimize(dq);                                                        \
            benchmark::DoNotOptimize(dqd);                                                       \
        }                                                                                        \
    }                                                                                            \
    void NAME##_forward_dynamics_derivatives_sse2(benchmark::State& st) {                        \
        State<TAG> s;                                                                            \
        NS::Matrix dq, dqd, dtau;                                                                \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            NS::forward_dynamics_derivatives<double>(s.q, s.qd, s.tau, dq, dqd, dtau, s.p);      \
            benchmark::DoNotOptimize(dq);                                                        \
            benchmark::DoNotOptimize(dqd);                                                       \
            benchmark::DoNotOptimize(dtau);                                                      \
        }                                                                                        \
    }                                                                                            \
    void NAME##_regressor(benchmark::State& st) {                                                \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::regressor(s.q, s.qd, s.qdd, s.p);                                       \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    void NAME##_base_regressor(benchmark::State& st) {                                           \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            auto r = NS::base_regressor(s.q, s.qd, s.qdd, s.p);                                  \
            benchmark::DoNotOptimize(r);                                                         \
        }                                                                                        \
    }                                                                                            \
    /* every link's Jacobian: all at once, and link by link */                                  \
    void NAME##_frame_jacobians(benchmark::State& st) {                                          \
        State<TAG> s;                                                                            \
        NS::FrameJacobians J;                                                                    \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            NS::frame_jacobians(s.q, J, s.p);                                                    \
            benchmark::DoNotOptimize(J);                                                         \
            benchmark::ClobberMemory();                                                          \
        }                                                                                        \
    }                                                                                            \
    void NAME##_frame_jacobian_each_link(benchmark::State& st) {                                 \
        State<TAG> s;                                                                            \
        for (auto _ : st) {                                                                      \
            benchmark::DoNotOptimize(s.q);                                                       \
            for (int k = 0; k < NS::n_links; ++k) {                                              \
                auto J = NS::frame_jacobian(k, s.q, s.p);                                        \
                benchmark::DoNotOptimize(J);                                                     \
            }                                                                                    \
        }                                                                                        \
    }                                                                                            \
    BENCHMARK(NAME##_frame_jacobians);                                                           \
    BENCHMARK(NAME##_frame_jacobian_each_link);                                                  \
    BENCHMARK(NAME##_inverse_dynamics);                                                          \
    BENCHMARK(NAME##_regressor);                                                                 \
    BENCHMARK(NAME##_base_regressor);                                                            \
    BENCHMARK(NAME##_inverse_dynamics_derivatives);                                              \
    BENCHMARK(NAME##_forward_dynamics_derivatives);                                              \
    BENCHMARK(NAME##_mass_matrix);                                                               \
    BENCHMARK(NAME##_gravity);                                                                   \
    BENCHMARK(NAME##_forward_dynamics);                                                          \
    BENCHMARK(NAME##_inverse_dynamics_sse2);                                                     \
    BENCHMARK(NAME##_inverse_dynamics_derivatives_sse2);                                         \
    BENCHMARK(NAME##_forward_dynamics_derivatives_sse2);                                         \
    BENCHMARK(NAME##_forward_dynamics_sse2);

#define KDL_BENCHMARKS(NAME, FILE)                                                               \
    void NAME##_kdl_rne(benchmark::State& st) {                                                  \
        Kdl k(FILE);                                                                             \
        for (auto _ : st) {                                                                      \
            k.rne.CartToJnt(k.q, k.qd, k.qdd, k.wrenches, k.tau);                                \
            benchmark::DoNotOptimize(k.tau.data);                                                \
        }                                                                                        \
    }                                                                                            \
    void NAME##_kdl_mass_matrix(benchmark::State& st) {                                          \
        Kdl k(FILE);                                                                             \
        for (auto _ : st) {                                                                      \
            k.param.JntToMass(k.q, k.M);                                                         \
            benchmark::DoNotOptimize(k.M.data);                                                  \
        }                                                                                        \
    }                                                                                            \
    void NAME##_kdl_gravity(benchmark::State& st) {                                              \
        Kdl k(FILE);                                                                             \
        for (auto _ : st) {                                                                      \
            k.param.JntToGravity(k.q, k.g);                                                      \
            benchmark::DoNotOptimize(k.g.data);                                                  \
        }                                                                                        \
    }                                                                                            \
    /* every link's Jacobian (link l ends at segment 2 l + 2: support/kdl_oracle) */            \
    void NAME##_kdl_jacobian_each_link(benchmark::State& st) {                                   \
        Kdl k(FILE);                                                                             \
        for (auto _ : st) {                                                                      \
            for (size_t l = 0; l < k.numeric.links.size(); ++l) {                                \
                k.jac.JntToJac(k.q, k.J, static_cast<int>(2 * l + 2));                           \
                benchmark::DoNotOptimize(k.J.data);                                              \
            }                                                                                    \
        }                                                                                        \
    }                                                                                            \
    BENCHMARK(NAME##_kdl_jacobian_each_link);                                                    \
    BENCHMARK(NAME##_kdl_rne);                                                                   \
    BENCHMARK(NAME##_kdl_mass_matrix);                                                           \
    BENCHMARK(NAME##_kdl_gravity);

GENERATED_BENCHMARKS(puma560, eom::puma560, Puma)
KDL_BENCHMARKS(puma560, "puma560.yaml")
GENERATED_BENCHMARKS(kuka_iiwa7, eom::kuka_iiwa7, Kuka)
KDL_BENCHMARKS(kuka_iiwa7, "kuka_iiwa7.yaml")

}  // namespace

BENCHMARK_MAIN();
