#include "model/physical_checks.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace eomgen {

std::optional<double> value_at_defaults(const GiNaC::ex& e, const GiNaC::exmap& defaults) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(defaults));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (!n.is_real()) return std::nullopt;
    return n.to_double();
}

std::string inertia_problem(const Mat3& inertia, const GiNaC::exmap& defaults) {
    Eigen::Matrix3d I;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            const auto v = value_at_defaults(inertia[a][b], defaults);
            if (!v) return "";
            I(a, b) = *v;
        }
    const double tol = 1e-12 * std::max(1.0, I.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
    const Eigen::Vector3d p = eig.eigenvalues();
    if (p.minCoeff() < -tol) return "is not positive semi-definite";
    if (p[0] + p[1] < p[2] - tol || p[0] + p[2] < p[1] - tol || p[1] + p[2] < p[0] - tol)
        return "breaks the triangle inequality (each principal moment must be at most the sum of the other two)";
    return "";
}

}  // namespace eomgen
