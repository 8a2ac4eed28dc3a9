// NaN-safe numeric comparisons for the whole suite. Eigen's maxCoeff and
// std::max(worst, e) silently drop NaN (every comparison with NaN is false), so a
// result that is all NaN would "pass" a tolerance check built on them. Every helper
// here maps a NaN or an infinity to +inf, which no tolerance accepts.
#pragma once

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace eomgen::test {

/// ‖a − ref‖ / max(1, ‖ref‖) (Frobenius norms); +inf when a or ref holds a NaN or
/// an infinity, or their shapes differ.
double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref);
/// |a − ref| / max(1, |ref|); +inf when either is not finite.
double rel_err(double a, double ref);

/// max |a − b| over the entries; +inf when either holds a NaN or an infinity, or
/// their shapes differ.
double max_abs_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// max(worst, e) that keeps a NaN: +inf when either is NaN (use it in place of
/// std::max to accumulate the worst error over states).
double worst_of(double worst, double e);

/// |a - b| <= tol * max(1, |b|) (infinity norms); fails when the shapes differ or
/// either holds a NaN or an infinity.
::testing::AssertionResult close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol);

}  // namespace eomgen::test
