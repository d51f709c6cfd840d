#include "cases.hpp"

#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <cmath>

namespace rotviz::so3::testing {

std::vector<double> small_angles() {
  std::vector<double> a = {0.0};
  for (int e = -15; e <= -6; ++e) a.push_back(std::pow(10.0, e));
  for (double t : {kQuatExpSmallAngle, kQuatLogSmallNorm, kExpSmallAngle, kJacobianSmallAngle}) {
    a.push_back(t);
    a.push_back(std::nextafter(t, 0.0));
    a.push_back(t * (1.0 + 1e-6));
  }
  return a;
}

std::vector<double> near_pi_angles() {
  std::vector<double> a = {kPi, std::nextafter(kPi, 0.0)};
  for (int e = -15; e <= -6; ++e) a.push_back(kPi - std::pow(10.0, e));
  return a;
}

std::vector<Vector3> test_axes(std::mt19937_64& rng, int n_random) {
  std::vector<Vector3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(Matrix3::Identity().col(i));
    axes.push_back(-Matrix3::Identity().col(i));
  }
  axes.push_back(Vector3(1, 1, 1).normalized());
  axes.push_back(Vector3(-1, 2, -3).normalized());
  axes.push_back(Vector3(1e-9, 1, 0).normalized());
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < n_random; ++i) axes.push_back(Vector3(g(rng), g(rng), g(rng)).normalized());
  return axes;
}

std::vector<NamedRotvec> rotvec_cases(std::mt19937_64& rng, int n_random) {
  std::vector<NamedRotvec> cases;
  const std::vector<Vector3> axes = test_axes(rng, 3);
  auto label = [](const char* kind, double phi, const Vector3& u) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s phi=%.17g axis=(%.6g, %.6g, %.6g)", kind, phi, u.x(), u.y(),
                  u.z());
    return std::string(buf);
  };
  cases.push_back({"identity", Vector3::Zero()});
  for (const Vector3& u : axes) {
    for (double phi : small_angles()) cases.push_back({label("tiny", phi, u), phi * u});
    for (double phi : near_pi_angles()) cases.push_back({label("near-pi", phi, u), phi * u});
    for (double phi : {0.5 * kPi, 1.0, 2.0, -1.0}) cases.push_back({label("mid", phi, u), phi * u});
  }
  std::uniform_real_distribution<double> uni(0.0, kPi);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < n_random; ++i) {
    const Vector3 u = Vector3(g(rng), g(rng), g(rng)).normalized();
    const double phi = uni(rng);
    cases.push_back({label("random", phi, u), phi * u});
  }
  return cases;
}

std::vector<Matrix3> cube_rotations() {
  // All signed permutation matrices with det +1: the 24 rotations of the cube, which include
  // every multiple of 90 degrees about each coordinate axis.
  std::vector<Matrix3> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Matrix3 M = Matrix3::Zero();
      for (int r = 0; r < 3; ++r) M(r, p[r]) = (signs >> r) & 1 ? -1.0 : 1.0;
      if (M.determinant() > 0.0) out.push_back(M);
    }
  }
  return out;
}

double orthonormality_error(const Matrix3& R) {
  return (R.transpose() * R - Matrix3::Identity()).norm();  // Frobenius, the contract's norm
}

}  // namespace rotviz::so3::testing
