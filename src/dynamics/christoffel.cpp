#include "dynamics/christoffel.hpp"

#include "simplification/program_derivative.hpp"

namespace eomgen {

GiNaC::ex christoffel_symbol(const MassMatrixDerivative& dM, int i, int j, int k) {
    return (dM(k, i, j) + dM(j, i, k) - dM(i, j, k)) / 2;
}

namespace {

// The index of M_ij in the lower triangle by rows.
size_t lower_index(int i, int j) {
    if (i < j) std::swap(i, j);
    return static_cast<size_t>(i * (i + 1) / 2 + j);
}

}  // namespace

Program christoffel_program(const Program& mass_matrix_lower, const std::vector<GiNaC::symbol>& q,
                            const std::vector<GiNaC::symbol>& qd) {
    const int n = static_cast<int>(q.size());
    const Program dM = differentiate_program(mass_matrix_lower, q, "_dm");
    const size_t lower = static_cast<size_t>(n * (n + 1) / 2);
    const MassMatrixDerivative dM_at = [&](int k, int i, int j) {
        return dM.outputs[static_cast<size_t>(k) * lower + lower_index(i, j)];
    };
    Program C;
    C.temps = dM.temps;
    C.definitions = dM.definitions;
    C.notes = dM.notes;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            GiNaC::ex c = 0;
            for (int k = 0; k < n; ++k) c += christoffel_symbol(dM_at, i, j, k) * qd[k];
            C.outputs.push_back(c);
        }
    return C;
}

}  // namespace eomgen
