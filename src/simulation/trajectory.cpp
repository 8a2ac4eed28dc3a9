#include "simulation/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eomgen {

Profile parse_profile(const std::string& name) {
    if (name == "cubic") return Profile::Cubic;
    if (name == "quintic") return Profile::Quintic;
    if (name == "trapezoid") return Profile::Trapezoid;
    throw std::invalid_argument("unknown profile '" + name + "' (cubic, quintic or trapezoid)");
}

const char* profile_name(Profile p) {
    switch (p) {
        case Profile::Cubic: return "cubic";
        case Profile::Quintic: return "quintic";
        case Profile::Trapezoid: return "trapezoid";
    }
    return "?";
}

namespace {

using Coefficients = std::array<double, 6>;

// Cubic from (q0, v0) to (q1, v1) over T (Siciliano eq. 4.3).
Coefficients cubic(double q0, double v0, double q1, double v1, double T) {
    const double d = q1 - q0;
    return {q0, v0, (3 * d - (2 * v0 + v1) * T) / (T * T), (-2 * d + (v0 + v1) * T) / (T * T * T), 0, 0};
}

// Quintic from (q0, v0, a0) to (q1, v1, a1) over T (Siciliano eq. 4.4, solved).
Coefficients quintic(double q0, double v0, double a0, double q1, double v1, double a1, double T) {
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double d = q1 - q0;
    return {q0,
            v0,
            a0 / 2,
            (20 * d - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T2) / (2 * T3),
            (-30 * d + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T2) / (2 * T4),
            (12 * d - 6 * (v1 + v0) * T - (a0 - a1) * T2) / (2 * T5)};
}

}  // namespace

void JointTrajectory::add_piece(double start, std::vector<Coefficients> per_joint) {
    starts_.push_back(start);
    pieces_.push_back(std::move(per_joint));
}

JointTrajectory::JointTrajectory(Profile profile, const std::vector<std::vector<double>>& points,
                                 const std::vector<double>& times, double cruise_ratio) {
    if (points.size() < 2) throw std::invalid_argument("a trajectory needs at least a start and a goal");
    if (times.size() != points.size()) throw std::invalid_argument("one time per trajectory point is needed");
    dof_ = static_cast<int>(points.front().size());
    for (const auto& p : points)
        if (static_cast<int>(p.size()) != dof_) throw std::invalid_argument("trajectory points differ in size");
    for (size_t k = 1; k < times.size(); ++k)
        if (!(times[k] > times[k - 1])) throw std::invalid_argument("trajectory times must increase strictly");
    if (profile == Profile::Trapezoid && !(cruise_ratio > 1 && cruise_ratio <= 2))
        throw std::invalid_argument("the cruise ratio must lie in (1, 2]");
    const size_t K = points.size() - 1;  // segments
    const auto n = static_cast<size_t>(dof_);

    // Velocities at the points for cubic and quintic: Siciliano eq. (4.9).
    std::vector<std::vector<double>> v(points.size(), std::vector<double>(n, 0.0));
    for (size_t k = 1; k < K; ++k)
        for (size_t j = 0; j < n; ++j) {
            const double s0 = (points[k][j] - points[k - 1][j]) / (times[k] - times[k - 1]);
            const double s1 = (points[k + 1][j] - points[k][j]) / (times[k + 1] - times[k]);
            v[k][j] = (s0 > 0) == (s1 > 0) && s0 != 0 && s1 != 0 ? (s0 + s1) / 2 : 0.0;
        }

    for (size_t k = 0; k < K; ++k) {
        const double T = times[k + 1] - times[k];
        if (profile == Profile::Trapezoid) {
            // LSPB: blend t_c = T - Δ/q̇_c = T (1 - 1/ratio), acceleration q̇_c / t_c.
            const double tc = T * (1 - 1 / cruise_ratio);
            std::vector<Coefficients> accel(n), cruise(n), decel(n);
            for (size_t j = 0; j < n; ++j) {
                const double q0 = points[k][j], q1 = points[k + 1][j];
                const double vc = cruise_ratio * (q1 - q0) / T;
                const double a = vc / tc;
                accel[j] = {q0, 0, a / 2, 0, 0, 0};
                cruise[j] = {q0 + a * tc * tc / 2, vc, 0, 0, 0, 0};
                decel[j] = {q1 - a * tc * tc / 2, vc, -a / 2, 0, 0, 0};
            }
            add_piece(times[k], accel);
            if (T - 2 * tc > 0) add_piece(times[k] + tc, cruise);  // ratio 2: no cruise
            add_piece(times[k + 1] - tc, decel);
        } else {
            std::vector<Coefficients> c(n);
            for (size_t j = 0; j < n; ++j)
                c[j] = profile == Profile::Cubic
                           ? cubic(points[k][j], v[k][j], points[k + 1][j], v[k + 1][j], T)
                           : quintic(points[k][j], v[k][j], 0, points[k + 1][j], v[k + 1][j], 0, T);
            add_piece(times[k], c);
        }
    }
    end_ = times.back();
    final_ = points.back();
}

void JointTrajectory::evaluate(double t, double* q, double* qd, double* qdd) const {
    if (t >= end_) {
        for (int j = 0; j < dof_; ++j) q[j] = final_[j], qd[j] = 0, qdd[j] = 0;
        return;
    }
    t = std::max(t, starts_.front());  // before the start: the first point at rest
    const size_t k = static_cast<size_t>(std::upper_bound(starts_.begin(), starts_.end(), t) - starts_.begin()) - 1;
    const double s = t - starts_[k];
    for (int j = 0; j < dof_; ++j) {
        const Coefficients& a = pieces_[k][static_cast<size_t>(j)];
        // Horner's scheme for the polynomial and its first two derivatives.
        q[j] = ((((a[5] * s + a[4]) * s + a[3]) * s + a[2]) * s + a[1]) * s + a[0];
        qd[j] = (((5 * a[5] * s + 4 * a[4]) * s + 3 * a[3]) * s + 2 * a[2]) * s + a[1];
        qdd[j] = ((20 * a[5] * s + 12 * a[4]) * s + 6 * a[3]) * s + 2 * a[2];
    }
}

std::vector<double> JointTrajectory::breakpoints() const {
    std::vector<double> b = starts_;
    b.push_back(end_);
    return b;
}

}  // namespace eomgen
