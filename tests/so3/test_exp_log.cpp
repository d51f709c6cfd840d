// Exponential coordinates: exp, log, Jacobians, second-kind coordinates. Every named threshold
// is hit exactly, just below and just above.
#include "cases.hpp"
#include "eigen_matchers.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

namespace {

// Independent reference: the power series of the Jacobian coefficients in long double,
// sum_n (-1)^n t^(2n) / (2n + k)!  (k = 1: sin t / t, 2: (1 - cos t)/t^2, 3: (t - sin t)/t^3).
long double series(long double t, int k) {
  long double sum = 0, term = 1;
  for (int f = 1; f <= k; ++f) term /= f;  // 1/k!
  for (int n = 0; n < 30; ++n) {
    sum += term;
    term *= -t * t / ((2 * n + k + 1) * (2 * n + k + 2));
  }
  return sum;
}

// Matrix of I + a W + b W^2 in long double, rounded.
Matrix3 poly(const Vector3& w, long double a, long double b) {
  const Matrix3 W = hat(w);
  Eigen::Matrix<long double, 3, 3> Wl = W.cast<long double>();
  Eigen::Matrix<long double, 3, 3> M =
      Eigen::Matrix<long double, 3, 3>::Identity() + a * Wl + b * (Wl * Wl);
  return M.cast<double>();
}

std::vector<double> threshold_angles() {
  std::vector<double> t = small_angles();
  for (double x : {0.5, 1.0, 2.0, 3.0}) t.push_back(x);
  for (double x : near_pi_angles()) t.push_back(x);
  return t;
}

}  // namespace

TEST(ExpLog, ExpMatchesTheSeriesAndRodrigues) {
  std::mt19937_64 rng(20);
  for (const Vector3& u : test_axes(rng, 3)) {
    for (double t : threshold_angles()) {
      const Vector3 w = t * u;
      const Matrix3 R = exp(w);
      EXPECT_EIGEN_NEAR(R, poly(w, series(t, 1), series(t, 2)), 1e-15) << t;
      EXPECT_LT(orthonormality_error(R), 1e-14) << t;
      EXPECT_EIGEN_NEAR(R, rot(u, t), 1e-15) << t;
    }
  }
  EXPECT_EQ(exp(Vector3::Zero()), Matrix3::Identity());
}

TEST(ExpLog, LogInvertsExpIncludingPi) {
  std::mt19937_64 rng(21);
  for (const NamedRotvec& rc : rotvec_cases(rng, 1000)) {
    const double phi = rc.rotvec.norm();
    const Matrix3 R = exp(rc.rotvec);
    const Vector3 w = log(R);
    EXPECT_LE(w.norm(), kPi) << rc.label;
    EXPECT_LT(distance(exp(w), R), 2e-15) << rc.label;
    if (phi <= kPi - 1e-6) {
      // Away from pi the rotation vector itself comes back, to the conditioning of log.
      EXPECT_EIGEN_NEAR(w, rc.rotvec, 5e-16 + 5e-16 * phi) << rc.label;
    } else {
      EXPECT_LT(std::min((w - rc.rotvec).norm(), (w + rc.rotvec).norm()), 1e-8) << rc.label;
    }
  }
  // Exactly pi: a symmetric R = 2 u u^T - I, where (R - R^T) / (2 sin phi) is 0/0.
  for (const Vector3& u : test_axes(rng, 20)) {
    const Matrix3 R = 2.0 * u * u.transpose() - Matrix3::Identity();
    const Vector3 w = log(R);
    EXPECT_NEAR(w.norm(), kPi, 1e-15);
    EXPECT_NEAR(std::abs(w.normalized().dot(u)), 1.0, 1e-15);
  }
  EXPECT_EQ(log(Matrix3::Identity()), Vector3::Zero());
}

TEST(ExpLog, JacobiansMatchTheirDefinition) {
  // exp(w + dw) = exp(J_l dw) exp(w) = exp(w) exp(J_r dw) to first order; central differences.
  std::mt19937_64 rng(22);
  const double h = 1e-6;
  for (const Vector3& u : test_axes(rng, 3)) {
    for (double t : {0.0, 1e-8, kJacobianSmallAngle, 0.5, 2.0, 3.0, kPi - 1e-6}) {
      const Vector3 w = t * u;
      Matrix3 Jl, Jr;
      for (int k = 0; k < 3; ++k) {
        const Vector3 d = h * Matrix3::Identity().col(k);
        Jl.col(k) =
            (log(exp(w + d) * exp(w).transpose()) - log(exp(w - d) * exp(w).transpose())) / (2 * h);
        Jr.col(k) =
            (log(exp(w).transpose() * exp(w + d)) - log(exp(w).transpose() * exp(w - d))) / (2 * h);
      }
      EXPECT_EIGEN_NEAR(J_left(w), Jl, 1e-8) << t;
      EXPECT_EIGEN_NEAR(J_right(w), Jr, 1e-8) << t;
      EXPECT_EIGEN_NEAR(J_right(w), J_left(w).transpose(), 4e-16) << t;
    }
  }
}

TEST(ExpLog, JacobianSeriesAtTheirThresholds) {
  std::mt19937_64 rng(23);
  for (const Vector3& u : test_axes(rng, 2)) {
    for (double t : threshold_angles()) {
      const Vector3 w = t * u;
      // J_l = I + B W + C W^2 against the long-double series.
      EXPECT_EIGEN_NEAR(J_left(w), poly(w, series(t, 2), series(t, 3)), 4e-16) << t;
      // Inverses, including at pi where cot(t/2) = 0 (the (1 + cos t)/(t sin t) form is 0/0).
      EXPECT_EIGEN_NEAR(J_left_inverse(w) * J_left(w), Matrix3::Identity(), 2e-15) << t;
      EXPECT_EIGEN_NEAR(J_right_inverse(w) * J_right(w), Matrix3::Identity(), 2e-15) << t;
    }
  }
  // D = 1/t^2 - cot(t/2)/(2t) at the threshold: the series and the closed form agree.
  const Vector3 below = std::nextafter(kJacobianSmallAngle, 0.0) * Vector3::UnitZ();
  const Vector3 above = kJacobianSmallAngle * Vector3::UnitZ();
  EXPECT_EIGEN_NEAR(J_left_inverse(below), J_left_inverse(above), 1e-17);
  // At pi exactly D = 1/pi^2.
  const Matrix3 Ji = J_left_inverse(kPi * Vector3::UnitX());
  EXPECT_NEAR(Ji(1, 1), 1.0 - kPi * kPi / (kPi * kPi), 1e-15);
}

TEST(ExpLog, SecondKindCoordinatesAreEulerAngles) {
  std::mt19937_64 rng(24);
  for (std::string_view name : all_sequence_names()) {
    const Sequence seq = parse_sequence(name);
    for (int n = 0; n < 50; ++n) {
      const Matrix3 R = random_rotation(rng);
      const std::array<Vector3, 3> xi = log_product(R, seq);
      EXPECT_LT(distance(exp_product(xi), R), 1e-14) << name;
      for (const Vector3& x : xi) EXPECT_EQ((x.array() != 0.0).count() <= 1, true) << name;
    }
  }
}
