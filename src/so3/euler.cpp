#include "so3/euler.hpp"

#include <Eigen/SVD>

#include <cassert>
#include <cmath>
#include <limits>

namespace rotviz::so3 {

namespace {

constexpr std::array<std::string_view, 24> kSequenceNames = {
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

// a + pi wrapped into [-pi, pi].
double add_pi(double a) {
  return a > 0.0 ? a - kPi : a + kPi;
}

// Best-fit angle of a rotation about coordinate axis n from M ~ R_n(theta):
// R_n(theta)[q][p] = sin, [p][q] = -sin, [p][p] = [q][q] = cos, (n, p, q) cyclic.
double angle_about(const Matrix3& M, int n) {
  const int p = (n + 1) % 3, q = (n + 2) % 3;
  return std::atan2(M(q, p) - M(p, q), M(p, p) + M(q, q));
}

// Angles (a, b, c) of the intrinsic product R = R_i(a) R_j(b) R_k(c), k = i (proper) or the third
// axis (Tait-Bryan). zero_first selects which of first/third is set to 0 when singular.
struct IntrinsicResult {
  Vector3 angles;
  double distance;
  bool singular;
  Combination combination;
};

IntrinsicResult solve_intrinsic(const Matrix3& R, int i, int j, int k, double tolerance,
                                bool zero_first) {
  const int m = 3 - i - j;                             // the axis that is neither i nor j
  const double eps = (j == (i + 1) % 3) ? 1.0 : -1.0;  // sign of the permutation (i, j, m)
  IntrinsicResult r{};
  double b;
  double b_singular;
  // One atan2 gives the middle angle b or its distance d to the singularity, whichever is the
  // small one (both accurate to ~1 ulp relative); the other follows by a subtraction that is
  // exact to ~1 ulp of pi/2 because it is >= pi/4.
  if (k != i) {  // Tait-Bryan: R[i][k] = eps sin b, |cos b| = |row i without column k|
    const double cb = std::sqrt(R(i, i) * R(i, i) + R(i, j) * R(i, j));
    const double sb = eps * R(i, k);
    const double s = sb >= 0.0 ? 1.0 : -1.0;
    if (cb >= std::abs(sb)) {
      b = std::atan2(sb, cb);
      r.distance = 0.5 * kPi - std::abs(b);
    } else {
      r.distance = std::atan2(cb, std::abs(sb));
      b = s * (0.5 * kPi - r.distance);
    }
    b_singular = s * 0.5 * kPi;
    r.combination = eps * s > 0.0 ? Combination::FirstPlusThird : Combination::FirstMinusThird;
  } else {  // proper: R[i][i] = cos b, sin b = |row i without column i| >= 0
    const double sb = std::sqrt(R(i, j) * R(i, j) + R(i, m) * R(i, m));
    const double cb = R(i, i);
    if (cb >= 0.0) {
      b = std::atan2(sb, cb);
      r.distance = b;
    } else {
      r.distance = std::atan2(sb, -cb);
      b = kPi - r.distance;
    }
    b_singular = cb >= 0.0 ? 0.0 : kPi;
    r.combination = cb >= 0.0 ? Combination::FirstPlusThird : Combination::FirstMinusThird;
  }
  r.singular = r.distance <= tolerance;
  if (r.singular) {
    const Matrix3 Rj = rot_axis(j, b_singular);
    if (zero_first) {
      r.angles = {0.0, b_singular, angle_about(Rj.transpose() * R, k)};  // R_j(b) R_k(c) = R
    } else {
      r.angles = {angle_about(R * Rj.transpose(), i), b_singular, 0.0};  // R_i(a) R_j(b) = R
    }
    return r;
  }
  double a;
  if (k != i) {
    a = std::atan2(-eps * R(j, k), R(k, k));  // column k: (.., -eps sin a cos b, cos a cos b)
  } else {
    a = std::atan2(R(j, i), -eps * R(m, i));  // column i: (.., sin a sin b, -eps cos a sin b)
  }
  // Residual: row j of R_i(a)^T R is row j of R_k(c); col j of R_i(a) = cos a e_j + eps sin a e_m.
  const double ca = std::cos(a), sa = std::sin(a);
  const Eigen::RowVector3d n = ca * R.row(j) + (eps * sa) * R.row(m);
  double c;
  if (k != i) {
    c = std::atan2(eps * n(i), n(j));  // R_k(c)[j][i] = eps sin c, [j][j] = cos c
  } else {
    c = std::atan2(-eps * n(m), n(j));  // R_i(c)[j][m] = -eps sin c, [j][j] = cos c
  }
  r.angles = {a, b, c};
  return r;
}

}  // namespace

std::string Sequence::name() const {
  std::string s(3, ' ');
  for (int n = 0; n < 3; ++n) s[n] = static_cast<char>((intrinsic ? 'X' : 'x') + axes[n]);
  return s;
}

const std::array<std::string_view, 24>& all_sequence_names() {
  return kSequenceNames;
}

Sequence parse_sequence(std::string_view name) {
  for (std::string_view valid : kSequenceNames) {
    if (name == valid) {
      Sequence s;
      s.intrinsic = valid[0] >= 'X' && valid[0] <= 'Z';
      const char base = s.intrinsic ? 'X' : 'x';
      for (int n = 0; n < 3; ++n) s.axes[n] = valid[n] - base;
      return s;
    }
  }
  std::string msg = "unknown Euler sequence \"" + std::string(name) + "\"; valid sequences are";
  for (std::string_view valid : kSequenceNames) msg += " " + std::string(valid);
  msg += " (uppercase intrinsic, lowercase extrinsic)";
  throw InputError(msg);
}

Matrix3 euler_to_matrix(const Vector3& angles, const Sequence& seq) {
  // The product of three elementary rotations, each applied on the right as a rotation of two
  // columns (the same arithmetic as the full 3x3 products without the multiplications by 0, so
  // exact zeros and ones stay exact). Intrinsic R0 R1 R2; extrinsic R2 R1 R0.
  const int order[3] = {seq.intrinsic ? 0 : 2, 1, seq.intrinsic ? 2 : 0};
  Matrix3 R = rot_axis(seq.axes[order[0]], angles[order[0]]);
  for (int n = 1; n < 3; ++n) {
    const int axis = seq.axes[order[n]];
    const double c = std::cos(angles[order[n]]), s = std::sin(angles[order[n]]);
    const int p = (axis + 1) % 3, q = (axis + 2) % 3;
    for (int r = 0; r < 3; ++r) {
      const double a = R(r, p), b = R(r, q);
      R(r, p) = a * c + b * s;
      R(r, q) = b * c - a * s;
    }
  }
  return R;
}

std::string_view name(Combination c) {
  return c == Combination::FirstPlusThird ? "first+third" : "first-third";
}

EulerSolution matrix_to_euler(const Matrix3& R, const Sequence& seq, double tolerance) {
  assert(tolerance >= 0.0 && "matrix_to_euler: the singularity tolerance must be >= 0");
  const auto& ax = seq.axes;
  // Extrinsic (a, b, c) about l0, l1, l2 is R = R_l2(c) R_l1(b) R_l0(a): the intrinsic sequence
  // l2 l1 l0 with angles (c, b, a). Its canonical "third angle = 0" is then the intrinsic first.
  IntrinsicResult r = seq.intrinsic ? solve_intrinsic(R, ax[0], ax[1], ax[2], tolerance, false)
                                    : solve_intrinsic(R, ax[2], ax[1], ax[0], tolerance, true);
  EulerSolution sol;
  sol.canonical = seq.intrinsic ? r.angles : Vector3(r.angles[2], r.angles[1], r.angles[0]);
  sol.distance_to_singularity = r.distance;
  sol.singular = r.singular;
  if (r.singular) {
    const double sign = r.combination == Combination::FirstPlusThird ? 1.0 : -1.0;
    double v = sol.canonical[0] + sign * sol.canonical[2];  // third = 0: v = first, in range
    if (v > kPi) v -= 2.0 * kPi;
    if (v < -kPi) v += 2.0 * kPi;
    sol.family = EulerFamily{r.combination, v};
  } else {
    const double b = sol.canonical[1];
    const double b_alt = seq.proper() ? -b : (b >= 0.0 ? kPi - b : -kPi - b);
    sol.alternate = Vector3(add_pi(sol.canonical[0]), b_alt, add_pi(sol.canonical[2]));
  }
  return sol;
}

Matrix3 euler_rate_jacobian_world(const Vector3& angles, const Sequence& seq) {
  const auto& ax = seq.axes;
  const Matrix3 R0 = rot_axis(ax[0], angles[0]);
  const Matrix3 R1 = rot_axis(ax[1], angles[1]);
  const Matrix3 R2 = rot_axis(ax[2], angles[2]);
  const Matrix3 I = Matrix3::Identity();
  Matrix3 E;
  if (seq.intrinsic) {  // R = R0 R1 R2: omega = e0 da + R0 e1 db + R0 R1 e2 dc
    E.col(0) = I.col(ax[0]);
    E.col(1) = R0.col(ax[1]);
    E.col(2) = (R0 * R1).col(ax[2]);
  } else {  // R = R2 R1 R0: omega = R2 R1 e0 da + R2 e1 db + e2 dc
    E.col(0) = (R2 * R1).col(ax[0]);
    E.col(1) = R2.col(ax[1]);
    E.col(2) = I.col(ax[2]);
  }
  return E;
}

Matrix3 euler_rate_jacobian_body(const Vector3& angles, const Sequence& seq) {
  return euler_to_matrix(angles, seq).transpose() * euler_rate_jacobian_world(angles, seq);
}

RateJacobianInfo analyze_rate_jacobian(const Matrix3& E) {
  RateJacobianInfo info;
  info.determinant = E.determinant();
  const Eigen::JacobiSVD<Matrix3> svd(E);
  const Eigen::Vector3d s = svd.singularValues();
  info.condition_number = s[2] > 0.0 ? s[0] / s[2] : std::numeric_limits<double>::infinity();
  return info;
}

std::array<Vector3, 3> log_product(const Matrix3& R, const Sequence& seq, double tolerance) {
  const Vector3 a = matrix_to_euler(R, seq, tolerance).canonical;
  const Matrix3 I = Matrix3::Identity();
  std::array<Vector3, 3> xi;
  for (int n = 0; n < 3; ++n) {
    const int slot = seq.intrinsic ? n : 2 - n;  // position of angle n in the product
    xi[slot] = a[n] * I.col(seq.axes[n]);
  }
  return xi;
}

}  // namespace rotviz::so3
