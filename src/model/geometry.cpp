#include "model/geometry.hpp"

#include "simplification/inexact_numbers.hpp"

namespace eomgen {

using GiNaC::ex;

Vec3 vec3(const ex& x, const ex& y, const ex& z) { return Vec3{x, y, z}; }

Mat3 mat3_zero() {
    Mat3 m;
    for (auto& row : m)
        for (auto& e : row) e = 0;
    return m;
}

Mat3 mat3_identity() {
    Mat3 m = mat3_zero();
    for (int i = 0; i < 3; ++i) m[i][i] = 1;
    return m;
}

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const ex& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 mul(const Mat3& A, const Vec3& v) {
    Vec3 r;
    for (int i = 0; i < 3; ++i) r[i] = A[i][0] * v[0] + A[i][1] * v[1] + A[i][2] * v[2];
    return r;
}

Mat3 mul(const Mat3& A, const Mat3& B) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    return r;
}

Mat3 transpose(const Mat3& A) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = A[j][i];
    return r;
}

Mat3 add(const Mat3& A, const Mat3& B) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r[i][j] = A[i][j] + B[i][j];
    return r;
}

namespace {

// sin and cos of a placement angle. Angles GiNaC knows exactly (0, π/2, π/3, a
// symbol, ...) stay exact; a numeric angle without a closed form (0.294 rad) is
// evaluated in floating point, since carrying cos(147/500) symbolically only
// multiplies the size of every result without making it any more exact.
std::pair<ex, ex> cos_sin(const ex& a) {
    ex c = GiNaC::cos(a), s = GiNaC::sin(a);
    if (GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(a)) && (GiNaC::is_a<GiNaC::function>(c) || GiNaC::is_a<GiNaC::function>(s))) {
        c = to_working_precision(c);
        s = to_working_precision(s);
    }
    return {c, s};
}

}  // namespace

Mat3 rot_x(const ex& a) {
    const auto [c, s] = cos_sin(a);
    return Mat3{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}

Mat3 rot_y(const ex& a) {
    const auto [c, s] = cos_sin(a);
    return Mat3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}

Mat3 rot_z(const ex& a) {
    const auto [c, s] = cos_sin(a);
    return Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

ex trig_angle(const ex& a) { return GiNaC::is_a<GiNaC::function>(GiNaC::sin(a)) ? a : ex(-a); }

Mat3 rot_axis(const Vec3& u, const ex& a) {
    if (u[0].is_zero() && u[1].is_zero()) {
        if (u[2].is_equal(1)) return rot_z(a);
        if (u[2].is_equal(-1)) return rot_z(-a);
    }
    if (u[1].is_zero() && u[2].is_zero()) {
        if (u[0].is_equal(1)) return rot_x(a);
        if (u[0].is_equal(-1)) return rot_x(-a);
    }
    if (u[0].is_zero() && u[2].is_zero()) {
        if (u[1].is_equal(1)) return rot_y(a);
        if (u[1].is_equal(-1)) return rot_y(-a);
    }
    const auto [c, s] = cos_sin(a);
    const ex v = 1 - c;
    const ex x = u[0], y = u[1], z = u[2];
    return Mat3{{{c + x * x * v, x * y * v - z * s, x * z * v + y * s},
                 {y * x * v + z * s, c + y * y * v, y * z * v - x * s},
                 {z * x * v - y * s, z * y * v + x * s, c + z * z * v}}};
}

Mat3 rot_rpy(const Vec3& rpy) { return mul(rot_z(rpy[2]), mul(rot_y(rpy[1]), rot_x(rpy[0]))); }

Transform Transform::identity() { return Transform{mat3_identity(), Vec3{0, 0, 0}}; }

Transform compose(const Transform& a, const Transform& b) {
    return Transform{mul(a.R, b.R), add(mul(a.R, b.p), a.p)};
}

Transform translation(const Vec3& p) { return Transform{mat3_identity(), p}; }
Transform rotation(const Mat3& R) { return Transform{R, Vec3{0, 0, 0}}; }

Vec3 subs(const Vec3& v, const GiNaC::exmap& values) {
    return {v[0].subs(values), v[1].subs(values), v[2].subs(values)};
}
Mat3 subs(const Mat3& A, const GiNaC::exmap& values) { return {subs(A[0], values), subs(A[1], values), subs(A[2], values)}; }
Transform subs(const Transform& t, const GiNaC::exmap& values) { return {subs(t.R, values), subs(t.p, values)}; }

bool equal(const Vec3& a, const Vec3& b) {
    for (int i = 0; i < 3; ++i)
        if (!a[i].is_equal(b[i])) return false;
    return true;
}

bool is_identity(const Mat3& R) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (!R[i][j].is_equal(i == j ? 1 : 0)) return false;
    return true;
}

bool is_zero(const Vec3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); }

}  // namespace eomgen
