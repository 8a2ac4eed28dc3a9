#include "support/state_inputs.hpp"

#include <cmath>

#include "support/random_chain.hpp"

namespace eomgen::test {

Inputs inputs_of(const Model& m) {
    Inputs in;
    for (const auto& v : {m.q(), m.qd(), m.qdd()}) in.symbols.insert(in.symbols.end(), v.begin(), v.end());
    in.values.assign(in.symbols.size(), 0.0);
    for (const auto& p : m.parameters) {
        in.symbols.push_back(p.symbol);
        in.values.push_back(p.value ? *p.value : 1.0);
    }
    return in;
}

void random_state(const Model& m, std::mt19937& e, std::vector<double>& x, bool at_rest) {
    const int n = m.dof();
    for (int i = 0; i < n; ++i) {
        const bool prismatic = m.coordinate(i).type == JointType::Prismatic;
        x[i] = prismatic ? uniform(e, -1.0, 1.0) : uniform(e, -M_PI, M_PI);
        x[n + i] = at_rest ? 0.0 : uniform(e, -2.0, 2.0);
        x[2 * n + i] = at_rest ? 0.0 : uniform(e, -3.0, 3.0);
    }
}

}  // namespace eomgen::test
