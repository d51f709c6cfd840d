#pragma once
// Exponential coordinates: exp: so(3) -> SO(3), log: SO(3) -> so(3) (as rotation vectors, via
// hat/vee), the left and right Jacobians and their inverses, and canonical coordinates of the
// second kind (products of exponentials).
//
// Notation: w in R^3, theta = |w|, hat(w) in so(3). Lecture, "Exponential map onto SO(3)":
//   exp(hat(w)) = I + sin(theta)/theta hat(w) + (1 - cos(theta))/theta^2 hat(w)^2.
// Jacobians follow Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in robotics"
// (arXiv:1812.01537), Eqs. (143)-(146): exp(w + dw) ~ exp(J_l(w) dw) exp(w) = exp(w) exp(J_r(w)
// dw).
#include "so3/so3.hpp"

#include <array>

namespace rotviz::so3 {

/// Below this angle exp() uses the Taylor series A = sin(t)/t = 1 - t^2/6 + t^4/120 and
/// B = (1 - cos t)/t^2 = 1/2 - t^2/24 + t^4/720 (truncation error < t^6/5040 < 1e-25).
inline constexpr double kExpSmallAngle = 1e-4;

/// exp(hat(w)) by Rodrigues' formula I + A hat(w) + B hat(w)^2 with A = sin(t)/t,
/// B = (1 - cos t)/t^2 (whose cancellation is absolute, < 1 ulp of the entries), Taylor series
/// below kExpSmallAngle. Any finite w (|w| > pi wraps around).
/// Result orthonormal to a few ulps. Source: lecture, "Exponential map onto SO(3)".
Matrix3 exp(const Vector3& w);

/// log(R) as a rotation vector w with |w| = angle in [0, pi], R = exp(hat(w)). Computed from the
/// quaternion of Shepperd's method (largest of trace and diagonal; no division by sin(theta)):
/// w = 2 atan2(|v|, w0) v / |v|, Taylor series below kQuatLogSmallNorm (quaternion.hpp). Stable
/// at theta = pi, where (R - R^T) / (2 sin theta) is 0/0: there the axis comes from the largest
/// diagonal element and the symmetric part of R; either of +-w is valid at exactly pi.
/// Precondition: R in SO(3).
Vector3 log(const Matrix3& R);

/// Below this angle the Jacobians use Taylor series:
///   C = (t - sin t)/t^3 = 1/6 - t^2/120 + t^4/5040 - t^6/362880,
///   D = 1/t^2 - cot(t/2)/(2t) = 1/12 + t^2/720 + t^4/30240 + t^6/1209600
/// (truncation error < 1e-21 at t = 1e-2; the closed forms lose ~eps/t^2 relative below it).
inline constexpr double kJacobianSmallAngle = 1e-2;

/// Left Jacobian J_l(w) = I + (1 - cos t)/t^2 hat(w) + (t - sin t)/t^3 hat(w)^2
/// (Sola et al. Eq. (145)); exp(w + dw) = exp(J_l(w) dw) exp(w) to first order (world frame).
Matrix3 J_left(const Vector3& w);
/// Right Jacobian J_r(w) = J_l(-w) = J_l(w)^T (Eq. (143)); exp(w + dw) = exp(w) exp(J_r(w) dw)
/// (body frame). Also the map from d(w)/dt to the body angular velocity.
Matrix3 J_right(const Vector3& w);
/// J_l(w)^{-1} = I - hat(w)/2 + (1/t^2 - cot(t/2)/(2t)) hat(w)^2 (Eq. (146)), using cot(t/2)
/// rather than (1 + cos t)/(t sin t), which is 0/0 at t = pi. Precondition: |w| < 2 pi (J_l is
/// singular at 2 pi; for a log() result |w| <= pi).
Matrix3 J_left_inverse(const Vector3& w);
/// J_r(w)^{-1} = J_l(w)^{-T} (Eq. (144)). Precondition: |w| < 2 pi.
Matrix3 J_right_inverse(const Vector3& w);

/// Canonical coordinates of the second kind (lecture, "Summary: Coordinates for SO(3)"):
/// R = exp(hat(xi_1)) exp(hat(xi_2)) exp(hat(xi_3)). Euler angles are the special case
/// xi_n = angle_n e_{axis_n}; see euler.hpp for the inverse map.
Matrix3 exp_product(const std::array<Vector3, 3>& xi);

}  // namespace rotviz::so3
