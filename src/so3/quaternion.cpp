#include "so3/quaternion.hpp"

#include <cassert>
#include <cmath>
#include <sstream>

namespace rotviz::so3 {

Quaternion compose(const Quaternion& p, const Quaternion& q) {
  return {
      p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
      p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}

double norm(const Quaternion& q) {
  const double m =
      std::max(std::max(std::abs(q.w), std::abs(q.x)), std::max(std::abs(q.y), std::abs(q.z)));
  if (m == 0.0 || !std::isfinite(m)) return m;
  // Fast path without scaling when squares neither overflow nor underflow.
  if (m > 1e-150 && m < 1e150) return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const double w = q.w / m, x = q.x / m, y = q.y / m, z = q.z / m;
  return m * std::sqrt(w * w + x * x + y * y + z * z);
}

Quaternion normalize(const Quaternion& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
    std::ostringstream msg;
    msg << "quaternion [" << q.w << ", " << q.x << ", " << q.y << ", " << q.z
        << "] has a non-finite component";
    throw InputError(msg.str());
  }
  const double n = norm(q);
  if (n == 0.0) throw InputError("quaternion [0, 0, 0, 0] has norm 0 and is no rotation");
  const double m =
      std::max(std::max(std::abs(q.w), std::abs(q.x)), std::max(std::abs(q.y), std::abs(q.z)));
  if (m > 1e-150 && m < 1e150) return {q.w / n, q.x / n, q.y / n, q.z / n};
  // Scale by the largest component first so that neither n nor the quotients under/overflow.
  const Quaternion s{q.w / m, q.x / m, q.y / m, q.z / m};
  const double ns = norm(s);
  return {s.w / ns, s.x / ns, s.y / ns, s.z / ns};
}

Quaternion canonical(const Quaternion& q) {
  bool flip = q.w < 0.0;
  if (q.w == 0.0) {
    if (q.x != 0.0)
      flip = q.x < 0.0;
    else if (q.y != 0.0)
      flip = q.y < 0.0;
    else
      flip = q.z < 0.0;
  }
  // "+ 0.0" turns a -0 into +0, so that a printed w is never "-0".
  if (flip) return {-q.w + 0.0, -q.x + 0.0, -q.y + 0.0, -q.z + 0.0};
  return {q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0};
}

Vector3 act(const Quaternion& q, const Vector3& p) {
  assert(std::abs(norm(q) - 1.0) <= 1e-9 && "act: the quaternion must have unit norm");
  // p' = p + 2 w (v x p) + 2 v x (v x p)
  const Vector3 v = q.vec();
  const Vector3 t = 2.0 * v.cross(p);
  return p + q.w * t + v.cross(t);
}

Quaternion from_matrix(const Matrix3& R) {
  const double t = R(0, 0) + R(1, 1) + R(2, 2);
  Quaternion q;
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const double s = std::sqrt(1.0 + t);  // 2|w|, w > 0
    const double f = 0.5 / s;
    return {0.5 * s, (R(2, 1) - R(1, 2)) * f, (R(0, 2) - R(2, 0)) * f, (R(1, 0) - R(0, 1)) * f};
  }
  if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));  // 2|x|
    const double f = 0.5 / s;
    q = {(R(2, 1) - R(1, 2)) * f, 0.5 * s, (R(0, 1) + R(1, 0)) * f, (R(0, 2) + R(2, 0)) * f};
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = std::sqrt(1.0 - R(0, 0) + R(1, 1) - R(2, 2));  // 2|y|
    const double f = 0.5 / s;
    q = {(R(0, 2) - R(2, 0)) * f, (R(0, 1) + R(1, 0)) * f, 0.5 * s, (R(1, 2) + R(2, 1)) * f};
  } else {
    const double s = std::sqrt(1.0 - R(0, 0) - R(1, 1) + R(2, 2));  // 2|z|
    const double f = 0.5 / s;
    q = {(R(1, 0) - R(0, 1)) * f, (R(0, 2) + R(2, 0)) * f, (R(1, 2) + R(2, 1)) * f, 0.5 * s};
  }
  return canonical(q);
}

Quaternion from_rotvec(const Vector3& r) {
  const double phi = std::hypot(r.x(), r.y(), r.z());
  const double half = 0.5 * phi;
  double k;  // sin(phi/2) / phi
  if (phi < kQuatExpSmallAngle) {
    k = 0.5 - phi * phi / 48.0;  // Taylor: sin(phi/2)/phi = 1/2 - phi^2/48 + O(phi^4)
  } else {
    k = std::sin(half) / phi;
  }
  return {std::cos(half), k * r.x(), k * r.y(), k * r.z()};
}

Vector3 to_rotvec(const Quaternion& q_in) {
  assert(std::abs(norm(q_in) - 1.0) <= 1e-9 && "to_rotvec: the quaternion must have unit norm");
  const Quaternion q = canonical(q_in);
  const Vector3 v = q.vec();
  const double n = v.norm();  // sin(phi/2)
  double k;                   // phi / sin(phi/2) = 2 atan2(n, w) / n
  if (n < kQuatLogSmallNorm) {
    k = 2.0 / q.w * (1.0 - n * n / (3.0 * q.w * q.w));  // Taylor of 2 atan(n/w)/n
  } else {
    k = 2.0 * std::atan2(n, q.w) / n;
  }
  // Only an angle within a few ulps of pi can round |k v| above pi.
  return q.w < 1e-15 ? clamp_norm(k * v, kPi) : Vector3(k * v);
}

Vector3 clamp_norm(const Vector3& r, double limit) {
  // At angle pi the rounding of k v can put |r| one ulp above pi; shrink by ulps until it is not.
  Vector3 out = r;
  while (out.norm() > limit) out *= 1.0 - 0x1p-52;
  return out;
}

Quaternion from_axis_angle(const Vector3& u, double phi) {
  assert(std::abs(u.norm() - 1.0) <= 1e-9 && "from_axis_angle: the axis must be a unit vector");
  const double s = std::sin(0.5 * phi);
  return {std::cos(0.5 * phi), s * u.x(), s * u.y(), s * u.z()};
}

Quaternion slerp(const Quaternion& q0, const Quaternion& q1, double t, bool shortest) {
  assert(std::abs(norm(q0) - 1.0) <= 1e-9 && std::abs(norm(q1) - 1.0) <= 1e-9 &&
         "slerp: both quaternions must have unit norm");
  Quaternion r = compose(conjugate(q0), q1);  // q0* q1 = (cos Omega, u sin Omega)
  if (shortest && r.w < 0.0) r = {-r.w, -r.x, -r.y, -r.z};
  const Vector3 v = r.vec();
  const double n = v.norm();
  const double omega = std::atan2(n, r.w);  // in [0, pi]
  Vector3 step;                             // u sin(t Omega)
  if (omega < kSlerpSmallAngle) {
    step = t * v;  // sin(t Omega) / sin(Omega) = t + O(Omega^2)
  } else if (n == 0.0) {
    step = Vector3(std::sin(t * omega), 0.0, 0.0);  // q1 = -q0, shortest = false: any axis
  } else {
    step = (std::sin(t * omega) / n) * v;
  }
  const Quaternion rt{std::cos(t * omega), step.x(), step.y(), step.z()};
  return compose(q0, rt);
}

}  // namespace rotviz::so3
