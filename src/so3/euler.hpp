#pragma once
// Euler angles: the 12 sequences of three rotations about coordinate axes, intrinsic and
// extrinsic (24 strings), matrix <-> angles with both branches and the singular family, and the
// Euler-rate Jacobian. Lecture, "2 Euler Angles" and "Determination of Euler Angles".
//
// Conventions (design.md, binding):
//  - a sequence is three letters from xyz; UPPERCASE = intrinsic (body-fixed axes): ZYZ with
//    angles (a, b, c) is R = Rz(a) Ry(b) Rz(c); lowercase = extrinsic (world-fixed axes): zyz with
//    (a, b, c) is R = Rz(c) Ry(b) Rz(a). Angles are listed in the order of the letters.
//  - canonical ranges: first and third in [-pi, pi]; middle in [0, pi] for proper sequences
//    (first letter = last letter), in [-pi/2, pi/2] for Tait-Bryan sequences. The other branch
//    (the lecture's sigma = -1) is the "alternate": (a + pi, -b, c + pi) for proper sequences,
//    (a + pi, pi - b, c + pi) for Tait-Bryan ones, first and third wrapped into [-pi, pi].
//  - singular: middle angle 0 or pi (proper), +-pi/2 (Tait-Bryan). Then only one combination of
//    the first and third angle is fixed (lecture: "f(phi + psi)", "g(psi - phi)"), the canonical
//    solution has the third angle 0 and the middle angle exactly at the singularity.
#include "so3/so3.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rotviz::so3 {

/// An Euler sequence: three axis indices (0 = x, 1 = y, 2 = z) in letter order, and whether the
/// axes are body-fixed (intrinsic, uppercase) or world-fixed (extrinsic, lowercase).
struct Sequence {
  std::array<int, 3> axes{2, 1, 2};
  bool intrinsic = true;

  /// First letter = last letter (ZYZ, xyx, ...); otherwise Tait-Bryan (XYZ, zyx, ...).
  bool proper() const { return axes[0] == axes[2]; }
  /// The three-letter name, e.g. "ZYZ" or "xyz".
  std::string name() const;
  bool operator==(const Sequence& o) const { return axes == o.axes && intrinsic == o.intrinsic; }
};

/// The 24 valid sequence strings: 12 intrinsic (uppercase) then 12 extrinsic (lowercase).
const std::array<std::string_view, 24>& all_sequence_names();

/// Parse "ZYZ", "xyz", ... Throws InputError naming the string and listing all 24 valid ones
/// for anything else (wrong length, mixed case, repeated adjacent axis, other letters).
Sequence parse_sequence(std::string_view name);

/// R(angles) for the sequence (see the conventions above): the product of the three elementary
/// rotations, exploiting their zeros. Any finite angles.
Matrix3 euler_to_matrix(const Vector3& angles, const Sequence& seq);

/// Which combination of first and third angle a singular rotation fixes.
enum class Combination { FirstPlusThird, FirstMinusThird };
/// "first+third" or "first-third".
std::string_view name(Combination c);

/// The one-parameter family of angles of a singular rotation: every (first, middle, third) with
/// first +- third = value (mod 2 pi) and the middle angle at the singularity gives R.
struct EulerFamily {
  Combination combination = Combination::FirstPlusThird;
  double value = 0.0;  ///< in [-pi, pi]
};

/// Result of matrix_to_euler().
struct EulerSolution {
  Vector3 canonical = Vector3::Zero();  ///< angles in the canonical ranges
  std::optional<Vector3> alternate;     ///< the other branch; empty when singular
  bool singular = false;                ///< distance_to_singularity <= tolerance
  std::optional<EulerFamily> family;    ///< set when singular
  /// Geodesic angle from R to the nearest singular rotation of this sequence, which equals the
  /// distance of the middle angle from its singular value: min(b, pi - b) (proper) or
  /// pi/2 - |b| (Tait-Bryan). Computed as an atan2 of the two sides when it is the smaller angle,
  /// so accurate to ~1 ulp relative even at 1e-300.
  double distance_to_singularity = 0.0;
};

/// Default singularity tolerance, in radians: sqrt(eps) ~ 1.5e-8 rounded. For d > tolerance the
/// first and third angles are each determined only to ~eps / d (their split is ill-conditioned),
/// while the reconstruction of R stays exact; a singular R is reconstructed to within d. The
/// tolerance balances the two at ~1e-8.
inline constexpr double kDefaultSingularityTolerance = 1e-8;

/// Euler angles of R. The middle angle is an atan2 of a hypot against the cosine term, accurate
/// near the singularity where arccos(R_ii) would lose half the digits (scipy 1.10's as_euler at
/// gimbal lock is ~2e-8 off). The first angle comes from the column/row that does not involve the
/// third; the third is then taken from the residual R_i(a)^T R, so R is reconstructed to a few
/// ulps for every middle angle, even when the first angle is ill-determined (as Eigen's
/// eulerAngles does). Singular when distance_to_singularity <= tolerance: then the middle angle is
/// snapped to its singular value, the third angle is 0, and the first is the best fit.
/// Precondition: R in SO(3), tolerance >= 0.
EulerSolution matrix_to_euler(const Matrix3& R, const Sequence& seq,
                              double tolerance = kDefaultSingularityTolerance);

/// Euler-rate Jacobian in world coordinates: omega_world = E * (da, db, dc)/dt, with R(t) =
/// R(angles(t)) and hat(omega_world) = dR/dt R^T. Columns are the rotation axes in world
/// coordinates: for intrinsic e_1, R_1(a) e_2, R_1(a) R_2(b) e_3.
Matrix3 euler_rate_jacobian_world(const Vector3& angles, const Sequence& seq);
/// Euler-rate Jacobian in body coordinates: omega_body = R^T omega_world = E_body * rates, with
/// hat(omega_body) = R^T dR/dt.
Matrix3 euler_rate_jacobian_body(const Vector3& angles, const Sequence& seq);

/// Determinant and 2-norm condition number sigma_max / sigma_min of an Euler-rate Jacobian
/// (body and world ones share them: E_body = R^T E_world). |det| = |cos b| (Tait-Bryan) or
/// |sin b| (proper); det = 0 and condition = +inf at the singularity.
struct RateJacobianInfo {
  double determinant = 0.0;
  double condition_number = 0.0;
};
RateJacobianInfo analyze_rate_jacobian(const Matrix3& E);

/// Canonical coordinates of the second kind for the sequence (lecture: "See Euler angles"):
/// xi with R = exp(hat(xi_1)) exp(hat(xi_2)) exp(hat(xi_3)), i.e. xi_n = angle e_axis in
/// product order (for extrinsic sequences the product order is the reverse of the letters).
/// The inverse of exp_product() (exp_log.hpp) on such axes.
std::array<Vector3, 3> log_product(const Matrix3& R, const Sequence& seq,
                                   double tolerance = kDefaultSingularityTolerance);

}  // namespace rotviz::so3
