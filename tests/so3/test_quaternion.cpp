// Quaternions [w, x, y, z], Hamilton product, double cover, Shepperd, slerp.
#include "cases.hpp"
#include "eigen_matchers.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

namespace {
Eigen::Vector4d c(const Quaternion& q) {
  return q.coeffs();
}
}  // namespace

TEST(Quaternion, HamiltonProductOfTheBasis) {
  const Quaternion one{1, 0, 0, 0}, i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(c(compose(i, j)), c(k));  // ij = k
  EXPECT_EQ(c(compose(j, k)), c(i));  // jk = i
  EXPECT_EQ(c(compose(k, i)), c(j));  // ki = j
  EXPECT_EQ(c(compose(j, i)), -c(k));
  EXPECT_EQ(c(compose(i, i)), -c(one));  // i^2 = -1
  EXPECT_EQ(c(compose(j, j)), -c(one));
  EXPECT_EQ(c(compose(k, k)), -c(one));
  EXPECT_EQ(c(compose(one, k)), c(k));
}

TEST(Quaternion, ProductMatchesMatrixProductAndConjugateIsInverse) {
  std::mt19937_64 rng(10);
  for (int n = 0; n < 200; ++n) {
    const Quaternion p = from_matrix(random_rotation(rng)), q = from_matrix(random_rotation(rng));
    EXPECT_EIGEN_NEAR(to_matrix(compose(p, q)), to_matrix(p) * to_matrix(q), 4e-15);
    EXPECT_EIGEN_NEAR(c(compose(p, conjugate(p))), c(Quaternion{}), 1e-15);
    EXPECT_EIGEN_NEAR(to_matrix(conjugate(p)), to_matrix(p).transpose(), 1e-16);
    const Vector3 v(0.3, -1.0, 2.0);
    EXPECT_EIGEN_NEAR(act(p, v), to_matrix(p) * v, 1e-15);
  }
}

TEST(Quaternion, LectureFormOfTheUnitQuaternion) {
  // q = (cos(phi/2), u sin(phi/2)) for Rot(u, phi), and -q gives the same R (double cover).
  std::mt19937_64 rng(11);
  for (const NamedRotvec& rc : rotvec_cases(rng, 200)) {
    const double phi = rc.rotvec.norm();
    const Quaternion q = from_rotvec(rc.rotvec);
    EXPECT_NEAR(q.w, std::cos(phi / 2), 5e-16) << rc.label;
    if (phi > 0) {
      EXPECT_EIGEN_NEAR(q.vec(), rc.rotvec / phi * std::sin(phi / 2), 3e-16) << rc.label;
    }
    const Matrix3 R = to_matrix(q);
    EXPECT_LT(orthonormality_error(R), 1e-14) << rc.label;
    EXPECT_EIGEN_NEAR(to_matrix(Quaternion{-q.w, -q.x, -q.y, -q.z}), R, 0.0) << rc.label;
    EXPECT_EIGEN_NEAR(R, exp(rc.rotvec), 2e-15) << rc.label;
  }
}

TEST(Quaternion, ShepperdRoundTripOverAllCases) {
  std::mt19937_64 rng(12);
  auto check_q = [](const Matrix3& R, const std::string& label) {
    const Quaternion q = from_matrix(R);
    EXPECT_GE(q.w, 0.0) << label;
    EXPECT_NEAR(norm(q), 1.0, 1e-15) << label;
    EXPECT_LT(distance(to_matrix(q), R), 2e-15) << label;
  };
  for (const NamedRotvec& rc : rotvec_cases(rng, 500)) {
    const Quaternion q0 = canonical(from_rotvec(rc.rotvec));
    const Quaternion q = from_matrix(to_matrix(q0));
    check_q(to_matrix(q0), rc.label);
    // Same quaternion up to the double cover (at pi w = 0 and the sign is a convention).
    const double d = std::min((c(q) - c(q0)).norm(), (c(q) + c(q0)).norm());
    EXPECT_LT(d, 1e-15) << rc.label;
  }
  for (const Matrix3& R : cube_rotations()) check_q(R, "cube");
  // Each of the four branches of Shepperd's method: trace largest, and R11, R22, R33 largest.
  for (int axis = 0; axis < 3; ++axis) {
    const Matrix3 R = rot_axis(axis, 3.0);
    const Quaternion q = from_matrix(R);
    EXPECT_NEAR(q.w, std::cos(1.5), 2.3e-16);
    EXPECT_NEAR(q.vec()[axis], std::sin(1.5), 2.3e-16);
  }
}

TEST(Quaternion, NormalizeRejectsZeroAndNonFinite) {
  EXPECT_THROW(normalize({0, 0, 0, 0}), InputError);
  EXPECT_THROW(normalize({std::nan(""), 0, 0, 1}), InputError);
  EXPECT_THROW(normalize({1, std::numeric_limits<double>::infinity(), 0, 0}), InputError);
  EXPECT_THROW(normalize({1, 0, -std::numeric_limits<double>::infinity(), 0}), InputError);
  try {
    normalize({0, 0, 0, 0});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("norm 0"), std::string::npos) << e.what();
  }
  // Extreme but valid scales normalize without under/overflow.
  for (double s : {1e-310, 1e-200, 1.0, 1e200, 1e308}) {
    const Quaternion q = normalize({s, s, -s, s});
    EXPECT_EIGEN_NEAR(c(q), Eigen::Vector4d(0.5, 0.5, -0.5, 0.5), 1e-16) << s;
  }
  const Quaternion q = normalize({0, 3, 0, 4});
  EXPECT_EIGEN_NEAR(c(q), Eigen::Vector4d(0, 0.6, 0, 0.8), 1e-16);
}

TEST(Quaternion, CanonicalSign) {
  EXPECT_EQ(c(canonical({-0.5, 0.5, 0.5, 0.5})), Eigen::Vector4d(0.5, -0.5, -0.5, -0.5));
  EXPECT_EQ(c(canonical({0.0, -1.0, 0.0, 0.0})), Eigen::Vector4d(0, 1, 0, 0));
  EXPECT_EQ(c(canonical({0.0, 0.0, -0.6, 0.8})), Eigen::Vector4d(0, 0, 0.6, -0.8));
  EXPECT_EQ(c(canonical({0.0, 0.0, 0.0, -1.0})), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_FALSE(std::signbit(canonical({-0.0, 1.0, 0.0, 0.0}).w));  // never "-0"
}

TEST(Quaternion, RotvecRoundTripAndThresholds) {
  std::mt19937_64 rng(13);
  for (const NamedRotvec& rc : rotvec_cases(rng, 500)) {
    const Vector3 r = to_rotvec(from_rotvec(rc.rotvec));
    const double phi = rc.rotvec.norm();
    EXPECT_LE(r.norm(), kPi) << rc.label;
    if (phi < kPi - 1e-15) {
      EXPECT_EIGEN_NEAR(r, rc.rotvec, 1e-15 * (1 + phi)) << rc.label;
    } else {  // at pi either sign
      EXPECT_LT(std::min((r - rc.rotvec).norm(), (r + rc.rotvec).norm()), 2e-15) << rc.label;
    }
  }
  // The series branch of to_rotvec at its threshold equals 2 atan(n/w)/n of the closed form.
  for (double n : {kQuatLogSmallNorm, std::nextafter(kQuatLogSmallNorm, 0.0), 1e-8, 1e-12}) {
    const Quaternion q{std::sqrt(1 - n * n), n, 0, 0};
    const double expected =
        static_cast<double>(2.0L * std::atan2((long double)n, (long double)q.w));
    EXPECT_NEAR(to_rotvec(q).x(), expected, 4e-16 * expected) << n;
  }
  for (double t : {kQuatExpSmallAngle, std::nextafter(kQuatExpSmallAngle, 0.0), 1e-12}) {
    const Quaternion q = from_rotvec(Vector3(t, 0, 0));
    EXPECT_NEAR(q.x, static_cast<double>(std::sin((long double)t / 2)), 1e-16 * t) << t;
  }
}

TEST(Quaternion, Slerp) {
  std::mt19937_64 rng(14);
  for (int n = 0; n < 200; ++n) {
    const Quaternion q0 = from_matrix(random_rotation(rng));
    Quaternion q1 = from_matrix(random_rotation(rng));
    if (n % 2) q1 = {-q1.w, -q1.x, -q1.y, -q1.z};  // the other sign: shortest must not care
    EXPECT_LT(distance(to_matrix(slerp(q0, q1, 0.0)), to_matrix(q0)), 1e-15);
    EXPECT_LT(distance(to_matrix(slerp(q0, q1, 1.0)), to_matrix(q1)), 1e-15);
    const double total = distance(to_matrix(q0), to_matrix(q1));  // <= pi
    for (double t : {0.25, 0.5, 0.8}) {
      const Matrix3 Rt = to_matrix(slerp(q0, q1, t));
      // On the shortest geodesic: the distances add up, at constant speed.
      EXPECT_NEAR(distance(to_matrix(q0), Rt), t * total, 1e-13);
      EXPECT_NEAR(distance(Rt, to_matrix(q1)), (1 - t) * total, 1e-13);
      // Not shortest: the path on S^3 between q0 and q1 as given.
      const Quaternion s = slerp(q0, q1, t, false);
      const double dot = c(q0).dot(c(q1));
      const double omega = std::acos(std::clamp(dot, -1.0, 1.0));
      EXPECT_NEAR(c(s).dot(c(q0)), std::cos(t * omega), 1e-13);
    }
  }
  // Tiny angle (the linear branch) and q1 = -q0 without shortest (any axis, full turn).
  const Quaternion q0{1, 0, 0, 0};
  const Quaternion q1 = from_rotvec(Vector3(1e-12, 0, 0));
  EXPECT_NEAR(to_rotvec(slerp(q0, q1, 0.5)).x(), 5e-13, 1e-28);
  const Quaternion h = slerp(q0, {-1, 0, 0, 0}, 0.5, false);
  EXPECT_NEAR(std::abs(h.w), 0.0, 1e-16);
  EXPECT_NEAR(norm(h), 1.0, 1e-16);
}
