#pragma once
// Unit quaternions q = [w, x, y, z] = (s, v) (lecture, "Unit Quaternion"), Hamilton product
// (ij = k), canonical sign w >= 0. The unit quaternions are Spin(3), a double cover of SO(3):
// q and -q give the same rotation matrix.
#include "so3/so3.hpp"

#include <Eigen/Core>

#include <cassert>
#include <cmath>

namespace rotviz::so3 {

/// A quaternion w + x i + y j + z k. Not necessarily of unit norm; functions that need a unit
/// quaternion say so in their precondition.
struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  /// The vector part v = (x, y, z).
  Vector3 vec() const { return {x, y, z}; }
  /// As [w, x, y, z].
  Eigen::Vector4d coeffs() const { return {w, x, y, z}; }
  static Quaternion from_coeffs(const Eigen::Vector4d& c) { return {c[0], c[1], c[2], c[3]}; }
};

/// Hamilton product p q = (pw qw - pv.qv, pw qv + qw pv + pv x qv). With unit quaternions,
/// to_matrix(compose(p, q)) = to_matrix(p) to_matrix(q): first q, then p.
Quaternion compose(const Quaternion& p, const Quaternion& q);

/// Conjugate q* = (w, -v); the inverse of a unit quaternion.
inline Quaternion conjugate(const Quaternion& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

/// Euclidean norm sqrt(w^2 + x^2 + y^2 + z^2), without overflow or underflow (scaled).
double norm(const Quaternion& q);

/// q / |q|. User input: throws InputError when a component is NaN or infinite, or |q| = 0
/// (a zero quaternion is no rotation). Scales first, so 1e-300 and 1e300 components work.
Quaternion normalize(const Quaternion& q);

/// The canonical representative of {q, -q}: w > 0, or at w = 0 (angle pi) the first non-zero
/// of x, y, z positive.
Quaternion canonical(const Quaternion& q);

/// act(q, p) = q (0, p) q*, the vector rotated by the unit quaternion q. Precondition: |q| = 1.
Vector3 act(const Quaternion& q, const Vector3& p);

/// Rotation matrix of a unit quaternion (Hamilton, body to world):
///   R = [[1-2(y^2+z^2), 2(xy-wz), 2(xz+wy)], [2(xy+wz), 1-2(x^2+z^2), 2(yz-wx)],
///        [2(xz-wy), 2(yz+wx), 1-2(x^2+y^2)]].
/// Precondition: |q| = 1 within 1e-9 (asserted); normalize() user input first.
/// Inline: it is a handful of multiplications, and a call would double its cost.
inline Matrix3 to_matrix(const Quaternion& q) {
  assert(std::abs(norm(q) - 1.0) <= 1e-9 && "to_matrix: the quaternion must have unit norm");
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double xx = x * x, yy = y * y, zz = z * z;
  const double xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
  Matrix3 R;
  R << 1.0 - 2.0 * (yy + zz), 2.0 * (xy - wz), 2.0 * (xz + wy),  //
      2.0 * (xy + wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz - wx),   //
      2.0 * (xz - wy), 2.0 * (yz + wx), 1.0 - 2.0 * (xx + yy);
  return R;
}

/// Unit quaternion of a rotation matrix by Shepperd's method: of 4w^2 = 1 + tr R,
/// 4x^2 = 1 + 2 R11 - tr R, ... take the largest, which is >= 1/4, take its square root and get
/// the other three from the off-diagonal sums and differences divided by it. No division by a
/// small number anywhere, so it is stable for every R, including angle pi.
/// Returns the canonical sign (w >= 0). Precondition: R in SO(3); for an orthonormal R the result
/// has unit norm to a few ulps (no extra normalization). Source: Shepperd, "Quaternion from
/// rotation matrix", J. Guidance and Control 1(3), 1978.
Quaternion from_matrix(const Matrix3& R);

/// Threshold of the rotation-vector series: below |v| = kQuatLogSmallNorm, 2 atan2(|v|, w) / |v|
/// is replaced by its Taylor series 2/w (1 - |v|^2 / (3 w^2)) (error O(|v|^4), < 1e-32).
inline constexpr double kQuatLogSmallNorm = 1e-8;
/// Threshold of the exponential series: below |r| = kQuatExpSmallAngle, sin(|r|/2) / |r| is
/// replaced by 1/2 - |r|^2 / 48 (error O(|r|^4) < 1e-34).
inline constexpr double kQuatExpSmallAngle = 1e-8;

/// Unit quaternion of the rotation vector r = u phi: (cos(phi/2), u sin(phi/2)), any phi.
/// Precondition: r finite. Not canonicalized: |r| in (pi, 3 pi) gives w < 0.
Quaternion from_rotvec(const Vector3& r);

/// Rotation vector u phi of a unit quaternion, with phi = 2 atan2(|v|, |w|) in [0, pi] (the sign
/// of q is made canonical first, so |result| <= pi, enforced by clamp_norm). Precondition: |q| = 1.
Vector3 to_rotvec(const Quaternion& q);

/// r scaled down by a few ulps when its computed norm exceeds limit (the contract's |r| <= pi is
/// otherwise broken by one rounding at angle pi). A no-op unless |r| > limit by rounding.
Vector3 clamp_norm(const Vector3& r, double limit);

/// Unit quaternion of Rot(u, phi). Precondition: |u| = 1 (asserted within 1e-9).
Quaternion from_axis_angle(const Vector3& u, double phi);

/// Spherical linear interpolation q(t) = q0 (q0* q1)^t, t in [0, 1]. With shortest = true, q1 is
/// negated when q0.q1 < 0, so the path is the shorter geodesic of SO(3) (angle <= pi); with
/// shortest = false the path on S^3 from q0 to q1 as given (it may turn by up to 2 pi in SO(3)).
/// Computed with the angle Omega = 2 atan2(|q0 - q1|, |q0 + q1|)/2 and, below
/// kSlerpSmallAngle, linear interpolation (error O(Omega^2) < 1e-20).
/// Preconditions: |q0| = |q1| = 1. Source: Shoemake, "Animating rotation with quaternion curves",
/// SIGGRAPH 1985.
inline constexpr double kSlerpSmallAngle = 1e-10;
Quaternion slerp(const Quaternion& q0, const Quaternion& q1, double t, bool shortest = true);

}  // namespace rotviz::so3
