// An interval scalar type from outside the project for the scalar-template checks
// of the generated C++ (cpp_emitter_check_model.cpp): Boost.Interval with outward
// rounding of +, -, *, / and of the transcendental functions, behind a thin value
// type. (boost::numeric::interval itself converts from anything through a template
// constructor, which makes Eigen's products of matrix expressions ambiguous.)
// Comparisons are certain or throw (an interval straddling the other side).
#pragma once

#include <Eigen/Core>
#include <boost/numeric/interval.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace eomgen::test {

class Interval {
public:
    using Boost = boost::numeric::interval<
        double, boost::numeric::interval_lib::policies<
                    boost::numeric::interval_lib::save_state<boost::numeric::interval_lib::rounded_transc_std<double>>,
                    boost::numeric::interval_lib::checking_base<double>>>;
    Interval() = default;
    Interval(double x) : v_(x) {}  // NOLINT: implicit, as a double literal mixes with the generated code's values
    explicit Interval(const Boost& v) : v_(v) {}
    const Boost& boost() const { return v_; }
    double lower() const { return v_.lower(); }
    double upper() const { return v_.upper(); }

    Interval& operator+=(const Interval& o) { v_ += o.v_; return *this; }
    Interval& operator-=(const Interval& o) { v_ -= o.v_; return *this; }
    Interval& operator*=(const Interval& o) { v_ *= o.v_; return *this; }
    Interval& operator/=(const Interval& o) { v_ /= o.v_; return *this; }
    friend Interval operator-(const Interval& a) { return Interval(-a.v_); }
    friend Interval operator+(const Interval& a, const Interval& b) { return Interval(a.v_ + b.v_); }
    friend Interval operator-(const Interval& a, const Interval& b) { return Interval(a.v_ - b.v_); }
    friend Interval operator*(const Interval& a, const Interval& b) { return Interval(a.v_ * b.v_); }
    friend Interval operator/(const Interval& a, const Interval& b) { return Interval(a.v_ / b.v_); }
    friend bool operator<(const Interval& a, const Interval& b) { return a.v_ < b.v_; }
    friend bool operator>(const Interval& a, const Interval& b) { return a.v_ > b.v_; }
    friend bool operator<=(const Interval& a, const Interval& b) { return a.v_ <= b.v_; }
    friend bool operator>=(const Interval& a, const Interval& b) { return a.v_ >= b.v_; }
    friend bool operator==(const Interval& a, const Interval& b) { return a.v_ == b.v_; }
    friend bool operator!=(const Interval& a, const Interval& b) { return a.v_ != b.v_; }
    friend Interval sin(const Interval& a) { return Interval(boost::numeric::sin(a.v_)); }
    friend Interval cos(const Interval& a) { return Interval(boost::numeric::cos(a.v_)); }
    friend Interval tan(const Interval& a) { return Interval(boost::numeric::tan(a.v_)); }
    friend Interval sqrt(const Interval& a) { return Interval(boost::numeric::sqrt(a.v_)); }
    friend Interval exp(const Interval& a) { return Interval(boost::numeric::exp(a.v_)); }
    friend Interval log(const Interval& a) { return Interval(boost::numeric::log(a.v_)); }
    // tanh is increasing: glibc's tanh (within 2 units in the last place) at the
    // bounds, widened by 2 units each (Boost's directed-rounding tanh gives NaN for
    // large arguments).
    friend Interval tanh(const Interval& a) {
        double lo = std::tanh(a.lower()), hi = std::tanh(a.upper());
        for (int i = 0; i < 2; ++i) {
            lo = std::nextafter(lo, -2.0);
            hi = std::nextafter(hi, 2.0);
        }
        return Interval(Boost(std::max(lo, -1.0), std::min(hi, 1.0)));
    }
    friend Interval abs(const Interval& a) { return Interval(boost::numeric::abs(a.v_)); }

private:
    Boost v_;
};

}  // namespace eomgen::test

namespace Eigen {
template <>
struct NumTraits<eomgen::test::Interval> : GenericNumTraits<double> {
    using Real = eomgen::test::Interval;
    using NonInteger = eomgen::test::Interval;
    using Nested = eomgen::test::Interval;
    using Literal = eomgen::test::Interval;
    enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 2, AddCost = 4, MulCost = 8 };
    static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
    static Real dummy_precision() { return Real(1e-12); }
    static Real highest() { return Real(std::numeric_limits<double>::max()); }
    static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
    static int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace Eigen
