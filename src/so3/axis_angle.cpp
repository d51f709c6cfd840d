#include "so3/axis_angle.hpp"

#include <cassert>
#include <cmath>
#include <sstream>

namespace rotviz::so3 {

AxisAngle to_axis_angle(const Quaternion& q_in) {
  assert(std::abs(norm(q_in) - 1.0) <= 1e-9 && "to_axis_angle: the quaternion must be unit");
  const Quaternion q = canonical(q_in);
  const Vector3 v = q.vec();
  const double n = v.norm();  // sin(phi/2)
  AxisAngle aa;
  aa.angle = 2.0 * std::atan2(n, q.w);
  if (n == 0.0) return aa;  // identity: every axis works, none is returned
  aa.axis = v / n;
  if (kPi - aa.angle <= kAngleIsPiTolerance) aa.alternate_axis = -*aa.axis;
  return aa;
}

AxisAngle to_axis_angle(const Matrix3& R) {
  return to_axis_angle(from_matrix(R));
}

Quaternion from_axis_angle_input(const Vector3& axis, double angle) {
  if (!axis.allFinite() || !std::isfinite(angle)) {
    std::ostringstream msg;
    msg << "axis-angle has a non-finite component (axis [" << axis.x() << ", " << axis.y() << ", "
        << axis.z() << "], angle " << angle << ")";
    throw InputError(msg.str());
  }
  const double n = std::hypot(axis.x(), axis.y(), axis.z());
  if (n == 0.0) {
    if (angle == 0.0) return Quaternion{};
    std::ostringstream msg;
    msg << "axis-angle has a zero axis with a non-zero angle " << angle;
    throw InputError(msg.str());
  }
  if (!std::isfinite(n)) throw InputError("axis-angle axis is too large (its norm overflows)");
  const double s = std::sin(0.5 * angle);
  const Vector3 u = axis / n;
  return {std::cos(0.5 * angle), s * u.x(), s * u.y(), s * u.z()};
}

Quaternion from_rotvec_input(const Vector3& r) {
  if (!r.allFinite()) {
    std::ostringstream msg;
    msg << "rotation vector [" << r.x() << ", " << r.y() << ", " << r.z()
        << "] has a non-finite component";
    throw InputError(msg.str());
  }
  if (!std::isfinite(std::hypot(r.x(), r.y(), r.z())))
    throw InputError("rotation vector is too large (its norm overflows)");
  return from_rotvec(r);
}

}  // namespace rotviz::so3
