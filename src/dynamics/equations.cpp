#include "dynamics/equations.hpp"

namespace eomgen {

int coriolis_pair_index(int n, int j, int k) {
    // Pairs (0,1), (0,2), ..., (0,n-1), (1,2), ...
    return j * n - j * (j + 1) / 2 + (k - j - 1);
}

void split_centripetal_coriolis(const Model& model, Dynamics& d) {
    const int n = model.dof();
    const auto qd = model.qd();
    d.centripetal.assign(n, ExVector(n, 0));
    d.coriolis.assign(n, ExVector(n * (n - 1) / 2, 0));
    for (int i = 0; i < n; ++i) {
        // H is a quadratic form in q̇: its second derivatives are its coefficients.
        std::vector<GiNaC::ex> first(n);
        for (int j = 0; j < n; ++j) first[j] = d.H[i].diff(qd[j]);
        for (int j = 0; j < n; ++j) {
            d.centripetal[i][j] = first[j].diff(qd[j]) / 2;
            for (int k = j + 1; k < n; ++k) d.coriolis[i][coriolis_pair_index(n, j, k)] = first[j].diff(qd[k]);
        }
    }
}

}  // namespace eomgen
