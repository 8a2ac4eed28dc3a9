// Derivation time and result sizes: the planar n-link arm,
// n = 2 ... 10, and PUMA 560 with every length and inertial parameter symbolic,
// by Lagrange–Euler and by Newton–Euler (planar n <= 7 there: its simplified form
// grows about fourfold per link, 21 s at n = 8). Counters: operation counts of M (lower
// triangle) and τ after common-subexpression elimination.
#include <benchmark/benchmark.h>

#include <string>

#include "dynamics/lagrange.hpp"
#include "dynamics/newton_euler.hpp"
#include "model/model.hpp"
#include "simplification/cse.hpp"

namespace {

// A planar chain of n slender uniform links (lecture 1's arm, extended).
std::string planar_arm_yaml(int n) {
    std::string params, links;
    for (int i = 1; i <= n; ++i) {
        const std::string k = std::to_string(i);
        params += "  m" + k + ": 1.0\n  L" + k + ": 1.0\n";
        links += "  - name: link" + k + "\n    joint: {name: theta" + k + ", type: revolute}\n";
        links += "    origin: {xyz: [" + (i == 1 ? std::string("0") : "L" + std::to_string(i - 1)) + ", 0, 0]}\n";
        links += "    mass: m" + k + "\n    com: [L" + k + "/2, 0, 0]\n";
        links += "    inertia: {izz: m" + k + "*L" + k + "^2/12, iyy: m" + k + "*L" + k + "^2/12}\n";
    }
    return "name: planar_" + std::to_string(n) + "\ngravity: [0, -g, 0]\nparameters:\n" + params +
           "  g: 9.81\nlinks:\n" + links;
}

void report(benchmark::State& state, const eomgen::Model& m, const eomgen::Dynamics& d) {
    std::vector<GiNaC::ex> M;
    for (int i = 0; i < m.dof(); ++i)
        for (int j = 0; j <= i; ++j) M.push_back(d.M[i][j]);
    const auto cm = eomgen::count_operations(eomgen::eliminate_common_subexpressions(M));
    const auto ct = eomgen::count_operations(eomgen::eliminate_common_subexpressions(d.tau));
    state.counters["M_mul"] = static_cast<double>(cm.multiplications);
    state.counters["M_add"] = static_cast<double>(cm.additions);
    state.counters["tau_mul"] = static_cast<double>(ct.multiplications);
    state.counters["tau_add"] = static_cast<double>(ct.additions);
    state.counters["simplified"] = d.simplified ? 1 : 0;
}

void BM_derive_planar_lagrange(benchmark::State& state) {
    const eomgen::Model m = eomgen::parse_model(planar_arm_yaml(static_cast<int>(state.range(0))), "planar");
    eomgen::Dynamics d;
    for (auto _ : state) d = eomgen::derive_lagrange(m);
    report(state, m, d);
}
BENCHMARK(BM_derive_planar_lagrange)->DenseRange(2, 10)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_derive_planar_newton_euler(benchmark::State& state) {
    const eomgen::Model m = eomgen::parse_model(planar_arm_yaml(static_cast<int>(state.range(0))), "planar");
    eomgen::Dynamics d;
    for (auto _ : state) d = eomgen::derive_newton_euler(m);
    report(state, m, d);
}
BENCHMARK(BM_derive_planar_newton_euler)->DenseRange(2, 7)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_derive_puma560_symbolic(benchmark::State& state) {
    const eomgen::Model m = eomgen::load_model(EOMGEN_MODELS "/puma560.yaml");
    eomgen::Dynamics d;
    for (auto _ : state)
        d = state.range(0) == 0 ? eomgen::derive_lagrange(m) : eomgen::derive_newton_euler(m);
    report(state, m, d);
    state.SetLabel(state.range(0) == 0 ? "lagrange" : "newton-euler");
}
BENCHMARK(BM_derive_puma560_symbolic)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
