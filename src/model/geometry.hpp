// Small symbolic 3-vector / 3x3 matrix algebra on GiNaC expressions, and the
// elementary rotations and transforms the model and the kinematics are built from.
#pragma once

#include "model/model.hpp"

namespace eomgen {

Vec3 vec3(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z);
Mat3 mat3_identity();
Mat3 mat3_zero();
Vec3 add(const Vec3& a, const Vec3& b);
Vec3 sub(const Vec3& a, const Vec3& b);
Vec3 scale(const GiNaC::ex& s, const Vec3& a);
GiNaC::ex dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
Vec3 mul(const Mat3& A, const Vec3& v);
Mat3 mul(const Mat3& A, const Mat3& B);
Mat3 transpose(const Mat3& A);
Mat3 add(const Mat3& A, const Mat3& B);

/// Rotations by `angle` about x, y, z; about a unit `axis` (Rodrigues).
Mat3 rot_x(const GiNaC::ex& angle);
Mat3 rot_y(const GiNaC::ex& angle);
Mat3 rot_z(const GiNaC::ex& angle);
/// The angle whose sin and cos stay functions in rot_axis(u, a): a, or −a where
/// GiNaC writes sin(a) as −sin(−a) (a coupled joint's −q), so that sin and cos of it
/// can be replaced by temporaries.
GiNaC::ex trig_angle(const GiNaC::ex& a);
Mat3 rot_axis(const Vec3& axis, const GiNaC::ex& angle);
/// URDF's R(rpy) = Rz(yaw) · Ry(pitch) · Rx(roll).
Mat3 rot_rpy(const Vec3& rpy);

/// a · b for rigid transforms.
Transform compose(const Transform& a, const Transform& b);
Transform translation(const Vec3& p);
Transform rotation(const Mat3& R);

/// `values` substituted into every component.
Vec3 subs(const Vec3& v, const GiNaC::exmap& values);
Mat3 subs(const Mat3& A, const GiNaC::exmap& values);
Transform subs(const Transform& t, const GiNaC::exmap& values);

/// True when every component is (structurally) the same expression.
bool equal(const Vec3& a, const Vec3& b);
bool is_identity(const Mat3& R);
bool is_zero(const Vec3& v);

}  // namespace eomgen
