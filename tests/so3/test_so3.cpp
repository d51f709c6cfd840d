// SO(3) basics: hat/vee, elementary rotations, check, projection, group operations, distance,
// sampling.
#include "cases.hpp"
#include "eigen_matchers.hpp"
#include "so3/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

TEST(So3, HatIsCrossProductAndVeeInvertsIt) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  for (int i = 0; i < 100; ++i) {
    const Vector3 w(g(rng), g(rng), g(rng)), p(g(rng), g(rng), g(rng));
    EXPECT_EIGEN_NEAR(hat(w) * p, w.cross(p), 1e-15);
    EXPECT_EIGEN_NEAR(hat(w) + hat(w).transpose(), Matrix3::Zero(), 0.0);
    EXPECT_EQ(vee(hat(w)), w);
  }
}

TEST(So3, ElementaryRotationsMatchRodriguesAboutCoordinateAxes) {
  // Lecture exercise: "Set u to be a unit vector along x. Verify result is the same as Rot(x,
  // phi)."
  for (double phi : {0.0, 1e-8, 0.3, -1.2, kPi / 2, kPi - 1e-9, kPi, 4.0}) {
    EXPECT_EIGEN_NEAR(rot_x(phi), rot(Vector3::UnitX(), phi), 2e-16) << phi;
    EXPECT_EIGEN_NEAR(rot_y(phi), rot(Vector3::UnitY(), phi), 2e-16) << phi;
    EXPECT_EIGEN_NEAR(rot_z(phi), rot(Vector3::UnitZ(), phi), 2e-16) << phi;
    // Rodrigues: R = I cos + u u^T (1 - cos) + hat(u) sin, evaluated literally.
    const Vector3 u = Vector3(1, -2, 2) / 3.0;
    const Matrix3 R = Matrix3::Identity() * std::cos(phi) +
                      u * u.transpose() * (1 - std::cos(phi)) + hat(u) * std::sin(phi);
    EXPECT_EIGEN_NEAR(rot(u, phi), R, 1e-15) << phi;
  }
  EXPECT_EIGEN_NEAR(rot_axis(0, 0.7), rot_x(0.7), 0.0);
  EXPECT_EIGEN_NEAR(rot_axis(1, 0.7), rot_y(0.7), 0.0);
  EXPECT_EIGEN_NEAR(rot_axis(2, 0.7), rot_z(0.7), 0.0);
}

TEST(So3, CheckReportsOrthogonalityErrorAndDeterminant) {
  std::mt19937_64 rng(2);
  const Matrix3 R = random_rotation(rng);
  RotationCheck c = check(R);
  EXPECT_TRUE(c.is_rotation);
  EXPECT_LT(c.orthogonality_error, 1e-15);
  EXPECT_NEAR(c.determinant, 1.0, 1e-15);

  Matrix3 S = R;
  S(0, 0) += 1e-3;
  c = check(S);
  EXPECT_FALSE(c.is_rotation);
  EXPECT_NEAR(c.orthogonality_error, (S.transpose() * S - Matrix3::Identity()).norm(), 1e-18);
  EXPECT_TRUE(check(S, 1e-2).is_rotation);

  c = check(-R);  // orthogonal, det -1: a reflection, not a rotation
  EXPECT_FALSE(c.is_rotation);
  EXPECT_NEAR(c.determinant, -1.0, 1e-15);
  EXPECT_LT(c.orthogonality_error, 1e-15);

  Matrix3 N = R;
  N(1, 2) = std::nan("");
  EXPECT_FALSE(check(N).is_rotation);
}

TEST(So3, ProjectGivesTheNearestRotation) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const Matrix3 R = random_rotation(rng);
    EXPECT_LT(distance(project(R), R), 1e-15);
    Matrix3 M = R;
    for (int k = 0; k < 9; ++k) M(k) += 0.1 * g(rng);
    const Matrix3 P = project(M);
    EXPECT_LT(orthonormality_error(P), 1e-14);
    EXPECT_NEAR(P.determinant(), 1.0, 1e-14);
    // No nearby rotation is closer to M (Frobenius).
    const double best = (P - M).norm();
    for (int k = 0; k < 20; ++k) {
      const Vector3 d(g(rng), g(rng), g(rng));
      EXPECT_GE((rot(d.normalized(), 1e-3) * P - M).norm(), best - 1e-15);
    }
  }
  // A reflection projects to a rotation (det fixed), never to itself.
  const Matrix3 F = Vector3(1, 1, -1).asDiagonal();
  EXPECT_NEAR(project(F).determinant(), 1.0, 1e-15);
  // Near-orthonormal input: Newton's polar iteration agrees with the SVD.
  for (int i = 0; i < 50; ++i) {
    Matrix3 M = random_rotation(rng);
    for (int k = 0; k < 9; ++k) M(k) += 3e-7 * g(rng);
    EXPECT_EIGEN_NEAR(orthonormalize(M), project(M), 4e-15);
    EXPECT_LT(orthonormality_error(orthonormalize(M)), 1e-14);
  }
}

TEST(So3, GroupOperations) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 100; ++i) {
    const Matrix3 A = random_rotation(rng), B = random_rotation(rng), C = random_rotation(rng);
    const Vector3 p(1.0, -2.0, 0.5);
    EXPECT_EIGEN_NEAR(compose(compose(A, B), C), compose(A, compose(B, C)), 1e-15);
    EXPECT_EIGEN_NEAR(compose(A, inverse(A)), Matrix3::Identity(), 1e-15);
    EXPECT_EIGEN_NEAR(act(compose(A, B), p), act(A, act(B, p)), 1e-14);
    EXPECT_NEAR(act(A, p).norm(), p.norm(), 1e-14);  // lengths preserved
    const Vector3 q(0.3, 0.1, -0.7);                 // cross products preserved
    EXPECT_EIGEN_NEAR(act(A, p).cross(act(A, q)), act(A, p.cross(q)), 1e-14);
  }
}

TEST(So3, GeodesicDistanceIsTheRelativeAngle) {
  std::mt19937_64 rng(5);
  std::vector<double> angles = small_angles();
  for (double a : near_pi_angles()) angles.push_back(a);
  angles.push_back(1.0);
  for (const Vector3& u : test_axes(rng, 4)) {
    const Matrix3 A = random_rotation(rng);
    for (double phi : angles) {
      const Matrix3 B = A * rot(u, phi);
      // Relative accuracy near 0 (1e-15 of phi plus rounding of the product), absolute near pi.
      EXPECT_NEAR(distance(A, B), phi, 4e-16 + 1e-15 * phi) << phi;
      EXPECT_NEAR(angle(rot(u, phi)), phi, 1e-16 * phi + 5e-16) << phi;
    }
  }
  EXPECT_EQ(angle(Matrix3::Identity()), 0.0);
  EXPECT_EQ(angle(Vector3(1, -1, -1).asDiagonal()), kPi);
}

TEST(So3, RandomRotationsAreUniform) {
  // Haar measure: E[R] = 0 and the angle has density (1 - cos phi)/pi, so
  // P(phi <= pi/2) = (pi/2 - 1)/pi.
  std::mt19937_64 rng(6);
  const int n = 40000;
  Matrix3 mean = Matrix3::Zero();
  int below = 0;
  for (int i = 0; i < n; ++i) {
    const Matrix3 R = random_rotation(rng);
    ASSERT_LT(orthonormality_error(R), 1e-14);
    ASSERT_NEAR(R.determinant(), 1.0, 1e-14);
    mean += R / n;
    below += angle(R) <= kPi / 2;
  }
  // Each entry has variance 1/3: 5 sigma = 5 / sqrt(3 n).
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 5.0 / std::sqrt(3.0 * n));
  const double p = (kPi / 2 - 1) / kPi;
  EXPECT_NEAR(double(below) / n, p, 5.0 * std::sqrt(p * (1 - p) / n));
}
