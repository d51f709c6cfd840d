#include "so3/so3.hpp"

#include "so3/quaternion.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cassert>
#include <cmath>

namespace rotviz::so3 {

Matrix3 hat(const Vector3& w) {
  Matrix3 W;
  W << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return W;
}

Vector3 vee(const Matrix3& W) {
  return 0.5 * Vector3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

Matrix3 rot_x(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix3 R;
  R << 1.0, 0.0, 0.0,  //
      0.0, c, -s,      //
      0.0, s, c;
  return R;
}

Matrix3 rot_y(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix3 R;
  R << c, 0.0, s,     //
      0.0, 1.0, 0.0,  //
      -s, 0.0, c;
  return R;
}

Matrix3 rot_z(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix3 R;
  R << c, -s, 0.0,  //
      s, c, 0.0,    //
      0.0, 0.0, 1.0;
  return R;
}

Matrix3 rot_axis(int axis, double phi) {
  assert(axis >= 0 && axis < 3 && "rot_axis: axis index must be 0 (x), 1 (y) or 2 (z)");
  if (axis == 0) return rot_x(phi);
  if (axis == 1) return rot_y(phi);
  return rot_z(phi);
}

Matrix3 rot(const Vector3& u, double phi) {
  assert(std::abs(u.norm() - 1.0) <= 1e-9 && "rot: the axis must be a unit vector");
  const double c = std::cos(phi), s = std::sin(phi);
  const double k = 1.0 - c;  // its cancellation near 0 costs < 1 ulp of the O(1) entries
  const double x = u.x(), y = u.y(), z = u.z();
  Matrix3 R;
  R << c + k * x * x, k * x * y - s * z, k * x * z + s * y,  //
      k * x * y + s * z, c + k * y * y, k * y * z - s * x,   //
      k * x * z - s * y, k * y * z + s * x, c + k * z * z;
  return R;
}

RotationCheck check(const Matrix3& M, double tolerance) {
  RotationCheck c;
  c.orthogonality_error = (M.transpose() * M - Matrix3::Identity()).norm();
  c.determinant = M.determinant();
  c.is_rotation = M.allFinite() && c.orthogonality_error <= tolerance && c.determinant > 0.0;
  return c;
}

Matrix3 project(const Matrix3& M) {
  assert(M.allFinite() && "project: the matrix must be finite");
  const Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Matrix3& U = svd.matrixU();
  const Matrix3& V = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  return U * d.asDiagonal() * V.transpose();
}

Matrix3 orthonormalize(const Matrix3& M) {
  // Newton's polar iteration; from ||M^T M - I|| <= 1e-6 the error squares each step
  // (1e-6 -> 1e-12 -> 1e-24), so kSteps = 3 reaches rounding level with a margin.
  constexpr int kSteps = 3;
  Matrix3 X = M;
  for (int i = 0; i < kSteps; ++i) X = 0.5 * (X + X.inverse().transpose());
  return X;
}

double angle(const Matrix3& R) {
  const double s = vee(R).norm();            // sin(phi)
  const double c = 0.5 * (R.trace() - 1.0);  // cos(phi)
  return std::atan2(s, c);
}

double distance(const Matrix3& A, const Matrix3& B) {
  return angle(A.transpose() * B);
}

Matrix3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    const Quaternion q{gauss(rng), gauss(rng), gauss(rng), gauss(rng)};
    if (norm(q) > 1e-6) return to_matrix(normalize(q));  // rejection keeps the division safe
  }
}

}  // namespace rotviz::so3
