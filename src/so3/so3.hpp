#pragma once
// SO(3) as rotation matrices: hat/vee, elementary rotations, checks, projection, the group
// operations, the geodesic distance and uniform sampling.
//
// Frame convention (design.md): R maps body coordinates to world coordinates, p_world = R p_body
// (the lecture's q = R p). compose(A, B) = A B applies B first, then A.
#include "so3/error.hpp"

#include <Eigen/Dense>

#include <random>

namespace rotviz::so3 {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

/// pi to double precision.
inline constexpr double kPi = 3.141592653589793238462643383279502884;

/// hat(w) = [[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]], so hat(w) p = w x p.
/// Source: lecture, "Exponential map", p_dot = hat(omega) p.
Matrix3 hat(const Vector3& w);

/// vee(W) = (W32, W13, W21), the inverse of hat. Takes the skew-symmetric part
/// (W - W^T)/2 first, so vee(hat(w)) = w exactly and a non-skew input is not an error.
Vector3 vee(const Matrix3& W);

/// Rot(x, phi) = [[1, 0, 0], [0, c, -s], [0, s, c]]. Lecture, "X-Y-Z Euler Angles".
Matrix3 rot_x(double phi);
/// Rot(y, phi) = [[c, 0, s], [0, 1, 0], [-s, 0, c]].
Matrix3 rot_y(double phi);
/// Rot(z, phi) = [[c, -s, 0], [s, c, 0], [0, 0, 1]].
Matrix3 rot_z(double phi);
/// Rot(e_axis, phi) for axis index 0 (x), 1 (y), 2 (z). Precondition: 0 <= axis < 3.
Matrix3 rot_axis(int axis, double phi);

/// Rodrigues' formula Rot(u, phi) = I cos(phi) + u u^T (1 - cos(phi)) + hat(u) sin(phi)
/// (lecture, "Axis/Angle to Rotation Matrix"), element by element. The cancellation in
/// 1 - cos(phi) near 0 is absolute (< 1 ulp of the entries), so no series is needed here.
/// Orthonormal to a few ulps for every phi.
/// Precondition: |u| = 1 (asserted within 1e-9); use axis_angle.hpp for user input.
Matrix3 rot(const Vector3& u, double phi);

/// Result of check(): ||R^T R - I||_F, det(R) and whether R is a rotation within the tolerance.
struct RotationCheck {
  double orthogonality_error = 0.0;  ///< ||R^T R - I||_F
  double determinant = 0.0;          ///< det(R)
  bool is_rotation = false;          ///< orthogonality_error <= tolerance && determinant > 0
};

/// Default tolerance of check() on ||R^T R - I||_F (the `rotviz convert` contract).
inline constexpr double kRotationCheckTolerance = 1e-6;

/// Is M in SO(3)? Reports ||M^T M - I||_F and det(M); a rotation needs both
/// ||M^T M - I||_F <= tolerance and det(M) > 0. Non-finite entries give is_rotation = false.
RotationCheck check(const Matrix3& M, double tolerance = kRotationCheckTolerance);

/// The rotation nearest to M in the Frobenius norm (orthogonal Procrustes): with M = U S V^T,
/// R = U diag(1, 1, det(U V^T)) V^T. The det fix keeps R in SO(3) when det(M) < 0 (then R is the
/// nearest rotation, not the nearest orthogonal matrix). Precondition: M finite. Source: Higham,
/// "Matrix nearness problems and applications" (1989), Sec. 4; Kabsch (1976).
Matrix3 project(const Matrix3& M);

/// Orthonormalize a matrix that is already close to a rotation (||M^T M - I||_F <= 1e-6, det > 0)
/// by Newton's iteration for the polar factor, X <- (X + X^{-T}) / 2, which converges
/// quadratically to the same nearest rotation as project(): two or three steps from 1e-6.
/// Source: Higham, "Computing the polar decomposition" (1986).
Matrix3 orthonormalize(const Matrix3& M);

/// compose(A, B) = A B: first B, then A (both body-to-world, the lecture's A_R_D = A_R_B B_R_D).
inline Matrix3 compose(const Matrix3& A, const Matrix3& B) {
  return A * B;
}
/// inverse(R) = R^T. Precondition: R in SO(3).
inline Matrix3 inverse(const Matrix3& R) {
  return R.transpose();
}
/// act(R, p) = R p, a body point expressed in the world frame.
inline Vector3 act(const Matrix3& R, const Vector3& p) {
  return R * p;
}

/// The rotation angle of R in [0, pi], atan2(|vee(R)|, (tr R - 1) / 2): accurate to ~1 ulp
/// absolute both near 0 (where acos((tr - 1)/2) loses half the digits) and near pi.
/// Precondition: R (close to) a rotation.
double angle(const Matrix3& R);

/// Geodesic distance on SO(3): the angle of A^T B, in [0, pi]. This is the metric used by every
/// round-trip test.
double distance(const Matrix3& A, const Matrix3& B);

/// A rotation uniformly distributed on SO(3) (Haar measure): a normalized 4D Gaussian quaternion.
/// Source: Shoemake, "Uniform random rotations", Graphics Gems III (1992).
Matrix3 random_rotation(std::mt19937_64& rng);

}  // namespace rotviz::so3
