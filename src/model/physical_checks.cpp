#include "model/physical_checks.hpp"

#include <array>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace eomgen {

namespace {

std::string number_with_digits(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

// The number of significant digits, 6 or as many more as it takes, at which the
// printed a, b, c still show a + b < c (a tensor just outside the bound would
// otherwise read "0.5 + 0.5 < 1").
int digits_showing_sum_below(double a, double b, double c) {
    int digits = 6;
    for (; digits < 17; ++digits) {
        auto printed = [&](double v) { return std::strtod(number_with_digits(v, digits).c_str(), nullptr); };
        if (printed(a) + printed(b) < printed(c)) break;
    }
    return digits;
}

// 6 significant digits: "0.0125", "-1.23607", "2.5e-05".
std::string short_number(double v) { return number_with_digits(v, 6); }

}  // namespace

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
    Eigen::Vector3d p = eig.eigenvalues();  // ascending
    // Round-off of the eigensolver (a moment of 1e-18 for a zero one) is not shown.
    for (int k = 0; k < 3; ++k)
        if (std::fabs(p[k]) <= tol) p[k] = 0;
    auto moments = [&](int digits) {
        return "principal moments " + number_with_digits(p[0], digits) + ", " + number_with_digits(p[1], digits) +
               ", " + number_with_digits(p[2], digits);
    };
    if (p[0] < -tol)
        return "is not positive semi-definite: " + moments(6) + ", and " + short_number(p[0]) +
               " < 0 (no principal moment may be negative)";
    // With the moments ascending and none negative, only the largest can exceed the
    // sum of the other two.
    if (p[0] + p[1] < p[2] - tol) {
        const int d = digits_showing_sum_below(p[0], p[1], p[2]);
        return "breaks the triangle inequality: " + moments(d) + ", and " + number_with_digits(p[0], d) + " + " +
               number_with_digits(p[1], d) + " < " + number_with_digits(p[2], d) +
               " (each principal moment must be at most the sum of the other two)";
    }
    return "";
}

bool turns_about_own_z(const Model& model, size_t link, const GiNaC::exmap& defaults) {
    // The link's z axis, carried towards the base frame by frame: x_parent = R x_child.
    std::array<double, 3> u{0, 0, 1};
    auto rotate = [&](const Mat3& R) {
        std::array<double, 3> out{};
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                const auto v = value_at_defaults(R[r][c], defaults);
                if (!v) return false;
                out[r] += *v * u[c];
            }
        u = out;
        return true;
    };
    for (int k = static_cast<int>(link); k >= 0; k = model.links[static_cast<size_t>(k)].parent) {
        const Link& l = model.links[static_cast<size_t>(k)];
        if (!rotate(l.post.R)) return false;  // now in the joint frame, which the joint turns about its axis
        if (l.joint.type == JointType::Revolute) {
            std::array<double, 3> a{};
            for (int c = 0; c < 3; ++c) {
                const auto v = value_at_defaults(l.joint.axis[c], defaults);
                if (!v) return false;
                a[c] = *v;
            }
            const double cross = std::hypot(u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]);
            if (cross > 1e-12 * std::hypot(a[0], a[1], a[2])) return false;
        }
        if (!rotate(l.pre.R)) return false;
    }
    return true;
}

int massless_moving_link(const Model& model, const GiNaC::exmap& defaults) {
    auto nonzero = [&](const GiNaC::ex& e) {
        const auto v = value_at_defaults(e, defaults);
        return !v || *v != 0;
    };
    const size_t n = model.links.size();
    std::vector<bool> carries(n, false);  // the link or a link below it has mass or inertia
    for (size_t i = n; i-- > 0;) {
        const Link& l = model.links[i];
        bool own = nonzero(l.mass);
        for (const auto& row : l.inertia)
            for (const auto& e : row) own = own || (l.has_inertia && nonzero(e));
        carries[i] = carries[i] || own;
        if (l.parent >= 0 && carries[i]) carries[static_cast<size_t>(l.parent)] = true;
    }
    // A coordinate moves mass when any joint it drives (its own, its followers') does.
    std::vector<bool> moves_mass(model.coordinate_links.size(), false);
    for (size_t i = 0; i < n; ++i) {
        const Joint& j = model.links[i].joint;
        const int q = model.drive(static_cast<int>(i)).index;
        if (q >= 0 && (carries[i] || (j.rotor && nonzero(j.rotor->inertia)))) moves_mass[static_cast<size_t>(q)] = true;
    }
    for (size_t q = 0; q < moves_mass.size(); ++q)
        if (!moves_mass[q]) return model.coordinate_links[q];
    return -1;
}

std::string massless_moving_link_message(const Model& model, int link) {
    const Link& l = model.links[static_cast<size_t>(link)];
    return "link '" + l.name + "' moves on joint '" + l.joint.name +
           "', but it and the links it carries have no mass and no inertia: the mass matrix would be singular "
           "(give the link a mass or an inertia, or make its joint fixed)";
}

}  // namespace eomgen
