#pragma once
// Axis-angle (u, phi) with |u| = 1 and phi in [0, pi] (lecture, "3 Axis/Angle Representation";
// design.md: angle in [0, pi], rotation vector = u phi). The map is one-to-one except at
// phi = 0 (tau = 3: no unique axis) and phi = pi (tau = -1: u and -u).
#include "so3/quaternion.hpp"
#include "so3/so3.hpp"

#include <optional>

namespace rotviz::so3 {

/// Angles within this of pi (one ulp of pi = 4.44e-16) count as "angle pi": both u and -u are
/// reported, as Rot(u, pi) = Rot(-u, pi) to double precision.
inline constexpr double kAngleIsPiTolerance = 4.5e-16;

/// Axis-angle of a rotation, with its ambiguities made explicit.
struct AxisAngle {
  std::optional<Vector3> axis;            ///< unit axis; empty at angle 0 (no unique axis)
  double angle = 0.0;                     ///< in [0, pi]
  std::optional<Vector3> alternate_axis;  ///< -axis when the angle is pi, else empty
};

/// Axis-angle of a unit quaternion: phi = 2 atan2(|v|, |w|), u = v / |v| with the sign of the
/// canonical quaternion (w >= 0). Precondition: |q| = 1.
AxisAngle to_axis_angle(const Quaternion& q);

/// Axis-angle of a rotation matrix through Shepperd's quaternion (stable at phi = pi, where
/// (R - R^T) / (2 sin phi) of the lecture's "Rotation Matrix to Axis/Angle" is 0/0).
/// Precondition: R in SO(3).
AxisAngle to_axis_angle(const Matrix3& R);

/// Unit quaternion of user-supplied axis-angle: the axis need not be unit (it is normalized) and
/// the angle may be any finite value (negative or beyond pi). Throws InputError for a non-finite
/// component, or a zero axis with a non-zero angle (a zero axis with angle 0 is the identity).
Quaternion from_axis_angle_input(const Vector3& axis, double angle);

/// Unit quaternion of a user-supplied rotation vector (any finite length; |r| > pi wraps).
/// Throws InputError for a non-finite component or a norm that overflows.
Quaternion from_rotvec_input(const Vector3& r);

}  // namespace rotviz::so3
