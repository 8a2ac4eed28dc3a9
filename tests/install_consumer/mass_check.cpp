// The header eomgen_generate() made from models/two_link_planar.yaml, evaluated:
// the planar 2R arm with slender uniform links (ME G511 Lecture 24),
//   M11 = m1 L1²/3 + m2 (L1² + L2²/3 + L1 L2 cos θ2),
//   M12 = m2 (L2²/3 + L1 L2 cos θ2 / 2),   M22 = m2 L2²/3,
//   G1 = (m1/2 + m2) g L1 cos θ1 + m2 g L2/2 cos(θ1+θ2),   G2 = m2 g L2/2 cos(θ1+θ2);
// at the defaults (m = L = 1, g = 9.81) and q = 0: M11 = 8/3, M12 = 5/6, M22 = 1/3.
#include "two_link_planar.hpp"

#include <cmath>
#include <iostream>

namespace arm = eom::two_link_planar;

namespace {

int failures = 0;

void near(double got, double want, const char* what) {
    if (std::abs(got - want) > 1e-12 * (1 + std::abs(want))) {
        std::cerr << "mass_check: FAILED: " << what << " = " << got << ", expected " << want << "\n";
        ++failures;
    }
}

}  // namespace

int main() {
    const arm::Parameters p;
    arm::Vector q = arm::Vector::Zero();
    arm::Matrix M = arm::mass_matrix(q);
    near(M(0, 0), 8.0 / 3.0, "M(0,0) at q = 0");
    near(M(0, 1), 5.0 / 6.0, "M(0,1) at q = 0");
    near(M(1, 1), 1.0 / 3.0, "M(1,1) at q = 0");

    const double states[][2] = {{0.3, -1.2}, {2.0, 0.7}, {-0.5, 3.0}};
    for (const auto& s : states) {
        q << s[0], s[1];
        M = arm::mass_matrix(q, p);
        const double c2 = std::cos(s[1]), c12 = std::cos(s[0] + s[1]);
        near(M(0, 0), p.m1 * p.L1 * p.L1 / 3 + p.m2 * (p.L1 * p.L1 + p.L2 * p.L2 / 3 + p.L1 * p.L2 * c2), "M(0,0)");
        near(M(0, 1), p.m2 * (p.L2 * p.L2 / 3 + p.L1 * p.L2 * c2 / 2), "M(0,1)");
        near(M(1, 1), p.m2 * p.L2 * p.L2 / 3, "M(1,1)");
        near(M(1, 0), M(0, 1), "M symmetric");
        if (!(M(0, 0) > 0 && M.determinant() > 0)) {
            std::cerr << "mass_check: FAILED: M is not positive definite\n";
            ++failures;
        }
        const arm::Vector G = arm::gravity(q, p);
        near(G(0), (p.m1 / 2 + p.m2) * p.g * p.L1 * std::cos(s[0]) + p.m2 * p.g * p.L2 / 2 * c12, "G(0)");
        near(G(1), p.m2 * p.g * p.L2 / 2 * c12, "G(1)");
    }
    if (failures == 0) std::cout << "mass_check: M and G match the closed form\n";
    return failures == 0 ? 0 : 1;
}
