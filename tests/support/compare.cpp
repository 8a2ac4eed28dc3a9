#include "support/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace eomgen::test {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
    if (a.rows() != ref.rows() || a.cols() != ref.cols()) return kInf;
    if (!a.allFinite() || !ref.allFinite()) return kInf;
    const double e = (a - ref).norm() / std::max(1.0, ref.norm());
    return std::isfinite(e) ? e : kInf;
}

double rel_err(double a, double ref) {
    if (!std::isfinite(a) || !std::isfinite(ref)) return kInf;
    const double e = std::abs(a - ref) / std::max(1.0, std::abs(ref));
    return std::isfinite(e) ? e : kInf;
}

double worst_of(double worst, double e) {
    if (std::isnan(worst) || std::isnan(e)) return kInf;
    return std::max(worst, e);
}

double max_abs_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    if (a.rows() != b.rows() || a.cols() != b.cols() || !a.allFinite() || !b.allFinite())
        return std::numeric_limits<double>::infinity();
    return (a - b).cwiseAbs().maxCoeff();
}

::testing::AssertionResult close(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol) {
    if (a.rows() != b.rows() || a.cols() != b.cols()) return ::testing::AssertionFailure() << "shape differs";
    // maxCoeff skips NaN: a NaN anywhere must fail, so finiteness is checked first.
    if (!a.allFinite() || !b.allFinite()) {
        std::ostringstream s;
        s << "not finite\nactual:\n" << a << "\nexpected:\n" << b;
        return ::testing::AssertionFailure() << s.str();
    }
    const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
    const double err = (a - b).cwiseAbs().maxCoeff();
    if (err <= tol * scale) return ::testing::AssertionSuccess();
    std::ostringstream s;
    s << "max difference " << err << " > " << tol << " * " << scale << "\nactual:\n" << a << "\nexpected:\n" << b;
    return ::testing::AssertionFailure() << s.str();
}

}  // namespace eomgen::test
