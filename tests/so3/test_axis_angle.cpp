// Axis-angle: angle in [0, pi], no axis at 0, u and -u at pi, stable near pi.
#include "cases.hpp"
#include "eigen_matchers.hpp"
#include "so3/axis_angle.hpp"
#include "so3/exp_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

TEST(AxisAngle, RoundTripOverAllCases) {
  std::mt19937_64 rng(30);
  for (const NamedRotvec& rc : rotvec_cases(rng, 1000)) {
    const double phi = rc.rotvec.norm();
    const Matrix3 R = exp(rc.rotvec);
    const AxisAngle aa = to_axis_angle(R);
    EXPECT_GE(aa.angle, 0.0) << rc.label;
    EXPECT_LE(aa.angle, kPi) << rc.label;
    if (phi == 0.0) {
      EXPECT_FALSE(aa.axis) << rc.label;
      EXPECT_EQ(aa.angle, 0.0);
      continue;
    }
    ASSERT_TRUE(aa.axis) << rc.label;
    EXPECT_NEAR(aa.axis->norm(), 1.0, 1e-15) << rc.label;
    EXPECT_LT(distance(rot(*aa.axis, aa.angle), R), 1e-15) << rc.label;
    EXPECT_NEAR(aa.angle, phi, 5e-16 + 1e-15 * phi) << rc.label;
    if (aa.alternate_axis) {
      EXPECT_EQ(*aa.alternate_axis, -*aa.axis);
      EXPECT_LT(distance(rot(*aa.alternate_axis, aa.angle), R), 3e-15) << rc.label;
    }
  }
}

TEST(AxisAngle, AmbiguitiesAtZeroAndPi) {
  // tau = 3: no unique axis.
  EXPECT_FALSE(to_axis_angle(Matrix3::Identity()).axis);
  EXPECT_FALSE(to_axis_angle(Matrix3::Identity()).alternate_axis);
  // tau = -1: u and -u. Exact half-turns about every cube axis, and Rot(u, pi) for random u.
  for (const Matrix3& R : cube_rotations()) {
    const AxisAngle aa = to_axis_angle(R);
    if (std::abs(R.trace() + 1.0) > 0.0) {
      EXPECT_FALSE(aa.alternate_axis);
      continue;
    }
    EXPECT_EQ(aa.angle, kPi);
    ASSERT_TRUE(aa.alternate_axis);
    EXPECT_EIGEN_NEAR(rot(*aa.axis, kPi), R, 1e-15);
    EXPECT_EIGEN_NEAR(rot(*aa.alternate_axis, kPi), R, 1e-15);
  }
  std::mt19937_64 rng(31);
  for (const Vector3& u : test_axes(rng, 20)) {
    const AxisAngle aa = to_axis_angle(from_axis_angle(u, kPi));
    EXPECT_EQ(aa.angle, kPi);
    ASSERT_TRUE(aa.alternate_axis);
    EXPECT_NEAR(std::abs(aa.axis->dot(u)), 1.0, 1e-15);
    // Just below pi only one axis is right.
    const AxisAngle below = to_axis_angle(from_axis_angle(u, kPi - 1e-12));
    EXPECT_FALSE(below.alternate_axis);
    EXPECT_NEAR(below.axis->dot(u), 1.0, 1e-15);
  }
}

TEST(AxisAngle, StableNearPiFromAMatrix) {
  // (R - R^T) / (2 sin phi) alone loses all digits at pi - 1e-12; Shepperd does not.
  std::mt19937_64 rng(32);
  for (const Vector3& u : test_axes(rng, 10)) {
    for (double phi : near_pi_angles()) {
      const AxisAngle aa = to_axis_angle(rot(u, phi));
      EXPECT_NEAR(aa.angle, phi, 5e-16);
      const double dot = aa.axis->dot(u);
      EXPECT_NEAR(std::abs(dot), 1.0, 1e-15) << phi;
      if (phi < kPi - 1e-13) {
        EXPECT_GT(dot, 0.0) << phi;  // the sign is determined there
      }
    }
  }
}

TEST(AxisAngle, UserInputIsValidated) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(from_axis_angle_input(Vector3::Zero(), 1.0), InputError);
  EXPECT_THROW(from_axis_angle_input(Vector3(std::nan(""), 0, 1), 1.0), InputError);
  EXPECT_THROW(from_axis_angle_input(Vector3(0, 0, 1), inf), InputError);
  EXPECT_THROW(from_rotvec_input(Vector3(0, inf, 1)), InputError);
  EXPECT_THROW(from_rotvec_input(Vector3(1.5e308, 1.5e308, 0)), InputError);
  EXPECT_EQ(to_matrix(from_axis_angle_input(Vector3::Zero(), 0.0)), Matrix3::Identity());
  // Non-unit axes are normalized; negative and large angles are allowed.
  EXPECT_EIGEN_NEAR(to_matrix(from_axis_angle_input(Vector3(0, 0, 5), -0.5)), rot_z(-0.5), 1e-16);
  EXPECT_EIGEN_NEAR(to_matrix(from_axis_angle_input(Vector3(0, 3, 0), 7.0)), rot_y(7.0), 1e-15);
  EXPECT_EIGEN_NEAR(to_matrix(from_rotvec_input(Vector3(4, 0, 0))), rot_x(4.0), 1e-15);
  try {
    from_axis_angle_input(Vector3::Zero(), 2.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero axis"), std::string::npos) << e.what();
  }
}
