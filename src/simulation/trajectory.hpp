// Joint-space trajectories through via points (Siciliano, Sciavicco, Villani &
// Oriolo, "Robotics: Modelling, Planning and Control", Springer 2009, §4.2).
//
// A trajectory is a piecewise polynomial of degree ≤ 5 in each joint, over pieces
// common to all joints, so that q, q̇ and q̈ at any time are one polynomial
// evaluation and the pieces' ends are the only times where q̈ may jump (the
// integrator restarts there). The profiles, between consecutive points k, k+1 with
// duration T_k:
//   cubic      q̇ given at the points (zero at the ends); §4.2.1, eq. (4.2)–(4.3).
//              Interior velocities by the heuristic rule of §4.2.2 (eq. 4.9):
//              zero where the slope changes sign, else the mean of the two slopes.
//   quintic    the same velocities and q̈ = 0 at every point (§4.2.1, eq. 4.4):
//              continuous accelerations.
//   trapezoid  linear segment with parabolic blends (LSPB, §4.2.1, eq. 4.8),
//              stopping at each point; cruise speed = cruise_ratio · |Δq| / T_k,
//              1 < ratio ≤ 2 (1.5: blends of T_k/3).
// Before the start and after the end the trajectory holds its end points at rest.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace eomgen {

enum class Profile { Cubic, Quintic, Trapezoid };

/// "cubic" | "quintic" | "trapezoid"; throws std::invalid_argument otherwise.
Profile parse_profile(const std::string& name);
const char* profile_name(Profile p);

class JointTrajectory {
public:
    /// `points`: the positions to pass through (start, via points..., goal), each
    /// with one value per joint; `times`: the same number of strictly increasing
    /// times. Throws std::invalid_argument on inconsistent sizes or times.
    JointTrajectory(Profile profile, const std::vector<std::vector<double>>& points,
                    const std::vector<double>& times, double cruise_ratio = 1.5);

    int dof() const { return dof_; }
    double start_time() const { return starts_.front(); }
    double end_time() const { return end_; }
    /// Position, velocity and acceleration at `t` (arrays of dof() doubles).
    void evaluate(double t, double* q, double* qd, double* qdd) const;
    /// The times where pieces meet (including start and end): q̈ may jump there.
    std::vector<double> breakpoints() const;

private:
    using Coefficients = std::array<double, 6>;  // a0 + a1 s + ... + a5 s^5, s = t - start
    void add_piece(double start, std::vector<Coefficients> per_joint);
    int dof_ = 0;
    std::vector<double> starts_;                     // piece start times, increasing
    std::vector<std::vector<Coefficients>> pieces_;  // [piece][joint]
    double end_ = 0;
    std::vector<double> final_;  // held after the end
};

}  // namespace eomgen
