#include "so3/exp_log.hpp"

#include "so3/quaternion.hpp"

#include <cassert>
#include <cmath>

namespace rotviz::so3 {

Matrix3 exp(const Vector3& w) {
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  double A, B;  // sin(t)/t, (1 - cos t)/t^2
  if (t < kExpSmallAngle) {
    A = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    B = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
  } else {
    // 1 - cos t loses relative digits for small t, but B multiplies w w^T ~ t^2: the absolute
    // error stays below 1 ulp of the entries.
    A = std::sin(t) / t;
    B = (1.0 - std::cos(t)) / t2;
  }
  // R = I + A hat(w) + B hat(w)^2 with hat(w)^2 = w w^T - t^2 I, element by element.
  const double x = w.x(), y = w.y(), z = w.z();
  const double d = 1.0 - B * t2;
  Matrix3 R;
  R << d + B * x * x, B * x * y - A * z, B * x * z + A * y,  //
      B * x * y + A * z, d + B * y * y, B * y * z - A * x,   //
      B * x * z - A * y, B * y * z + A * x, d + B * z * z;
  return R;
}

Vector3 log(const Matrix3& R) {
  return to_rotvec(from_matrix(R));
}

namespace {

// (1 - cos t)/t^2 and (t - sin t)/t^3 of the left Jacobian.
void jacobian_coefficients(double t2, double& B, double& C) {
  const double t = std::sqrt(t2);
  if (t < kJacobianSmallAngle) {
    B = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0));
    C = 1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0));
  } else {
    const double s = std::sin(0.5 * t);
    B = 2.0 * s * s / t2;
    C = (t - std::sin(t)) / (t2 * t);
  }
}

// 1/t^2 - cot(t/2)/(2t) of the inverse left Jacobian.
double jacobian_inverse_coefficient(double t2) {
  const double t = std::sqrt(t2);
  if (t < kJacobianSmallAngle) {
    return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0;
  }
  const double half = 0.5 * t;
  return 1.0 / t2 - std::cos(half) / (2.0 * t * std::sin(half));
}

}  // namespace

Matrix3 J_left(const Vector3& w) {
  double B, C;
  jacobian_coefficients(w.squaredNorm(), B, C);
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + B * W + C * (W * W);
}

Matrix3 J_right(const Vector3& w) {
  return J_left(-w);
}

Matrix3 J_left_inverse(const Vector3& w) {
  assert(w.norm() < 2.0 * kPi && "J_left_inverse: J_l is singular at |w| = 2 pi");
  const double D = jacobian_inverse_coefficient(w.squaredNorm());
  const Matrix3 W = hat(w);
  return Matrix3::Identity() - 0.5 * W + D * (W * W);
}

Matrix3 J_right_inverse(const Vector3& w) {
  return J_left_inverse(-w);
}

Matrix3 exp_product(const std::array<Vector3, 3>& xi) {
  return exp(xi[0]) * exp(xi[1]) * exp(xi[2]);
}

}  // namespace rotviz::so3
