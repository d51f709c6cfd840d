// Euler angles: the 24 sequences, both branches, the singular family, distance to the
// singularity, the Euler-rate Jacobian.
#include "cases.hpp"
#include "eigen_matchers.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

namespace {

// The singular middle angles of a sequence.
std::vector<double> singular_middles(const Sequence& s) {
  return s.proper() ? std::vector<double>{0.0, kPi} : std::vector<double>{-kPi / 2, kPi / 2};
}

void expect_canonical_ranges(const Vector3& a, const Sequence& s, const std::string& ctx) {
  EXPECT_GE(a[0], -kPi) << ctx;
  EXPECT_LE(a[0], kPi) << ctx;
  EXPECT_GE(a[2], -kPi) << ctx;
  EXPECT_LE(a[2], kPi) << ctx;
  if (s.proper()) {
    EXPECT_GE(a[1], 0.0) << ctx;
    EXPECT_LE(a[1], kPi) << ctx;
  } else {
    EXPECT_GE(a[1], -kPi / 2) << ctx;
    EXPECT_LE(a[1], kPi / 2) << ctx;
  }
}

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

// |singular value - b| with the singular value exact (pi and pi/2 are not doubles): the true
// distance of a double middle angle b from the singularity, in long double.
double true_distance(double mid, double b) {
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double exact =
      mid == 0.0 ? 0.0L : (mid > 0 ? 1 : -1) * (std::abs(mid) > 2 ? pi : pi / 2);
  return static_cast<double>(std::abs(exact - static_cast<long double>(b)));
}

}  // namespace

TEST(Euler, All24SequencesParseAndNameThemselves) {
  std::set<std::string> seen;
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    EXPECT_EQ(s.name(), name);
    EXPECT_EQ(s.intrinsic, name[0] >= 'A' && name[0] <= 'Z');
    EXPECT_EQ(s.proper(), name[0] == name[2]);
    EXPECT_NE(s.axes[0], s.axes[1]);
    EXPECT_NE(s.axes[1], s.axes[2]);
    seen.insert(std::string(name));
  }
  EXPECT_EQ(seen.size(), 24u);
}

TEST(Euler, UnknownSequencesListTheValidOnes) {
  for (const char* bad : {"", "ZY", "ZYZZ", "ZZY", "XyZ", "abc", "zyZ", "XXY", "xyy", "ZYW"}) {
    try {
      parse_sequence(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("\"" + std::string(bad) + "\""), std::string::npos) << msg;
      for (std::string_view name : all_sequence_names())
        EXPECT_NE(msg.find(" " + std::string(name)), std::string::npos) << name;
    }
  }
}

TEST(Euler, MatricesMatchTheLectureAndTheConventions) {
  // Lecture, "Determination of Euler Angles": R = Rot(z, phi) Rot(y, theta) Rot(z, psi).
  const double f = 0.4, t = 1.1, p = -2.3;
  const double cf = std::cos(f), sf = std::sin(f), ct = std::cos(t), st = std::sin(t),
               cp = std::cos(p), sp = std::sin(p);
  Matrix3 L;
  L << cf * ct * cp - sf * sp, -cf * ct * sp - sf * cp, cf * st,  //
      sf * ct * cp + cf * sp, -sf * ct * sp + cf * cp, sf * st,   //
      -st * cp, st * sp, ct;
  EXPECT_EIGEN_NEAR(euler_to_matrix({f, t, p}, parse_sequence("ZYZ")), L, 1e-15);
  // Extrinsic zyz (a, b, c) = Rz(c) Ry(b) Rz(a): the intrinsic ZYZ with the angles reversed.
  EXPECT_EIGEN_NEAR(euler_to_matrix({p, t, f}, parse_sequence("zyz")), L, 1e-15);
  // X-Y-Z (lecture: roll, pitch, yaw) R = Rot(x, a) Rot(y, b) Rot(z, c): R13 = sin b.
  const Matrix3 X = euler_to_matrix({f, t, p}, parse_sequence("XYZ"));
  EXPECT_NEAR(X(0, 2), std::sin(t), 1e-16);
  EXPECT_EIGEN_NEAR(X, rot_x(f) * rot_y(t) * rot_z(p), 1e-16);
  EXPECT_EIGEN_NEAR(euler_to_matrix({f, t, p}, parse_sequence("xyz")),
                    rot_z(p) * rot_y(t) * rot_x(f), 1e-16);
}

TEST(Euler, RandomRoundTripBothBranches) {
  std::mt19937_64 rng(40);
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (int n = 0; n < 2000; ++n) {
      const Matrix3 R = random_rotation(rng);
      const EulerSolution sol = matrix_to_euler(R, s);
      const std::string ctx(name);
      expect_canonical_ranges(sol.canonical, s, ctx);
      const Matrix3 Rc = euler_to_matrix(sol.canonical, s);
      EXPECT_LT(distance(Rc, R), 1e-14) << ctx;
      EXPECT_LT(orthonormality_error(Rc), 1e-14) << ctx;
      ASSERT_EQ(sol.singular, sol.distance_to_singularity <= kDefaultSingularityTolerance);
      if (sol.singular) continue;
      ASSERT_TRUE(sol.alternate) << ctx;
      const Vector3 alt = *sol.alternate;
      EXPECT_LT(distance(euler_to_matrix(alt, s), R), 1e-14) << ctx;
      // The other branch: middle angle outside its canonical range, first/third inside theirs.
      for (int k : {0, 2}) EXPECT_LE(std::abs(alt[k]), kPi) << ctx;
      if (s.proper()) {
        EXPECT_LE(alt[1], 0.0) << ctx;
      } else {
        EXPECT_GE(std::abs(alt[1]), kPi / 2) << ctx;
      }
      EXPECT_GT((alt - sol.canonical).norm(), 1.0) << ctx;
    }
  }
}

TEST(Euler, CanonicalSolutionRecoversCanonicalAngles) {
  // Angles drawn inside the canonical ranges come back exactly (to the conditioning).
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-kPi, kPi), up(0.2, kPi - 0.2), ut(-1.3, 1.3);
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (int n = 0; n < 200; ++n) {
      const Vector3 a(u(rng), s.proper() ? up(rng) : ut(rng), u(rng));
      const EulerSolution sol = matrix_to_euler(euler_to_matrix(a, s), s);
      EXPECT_EIGEN_NEAR(sol.canonical, a, 1e-14) << name;
    }
  }
}

TEST(Euler, AdversarialMiddleAnglesNearEverySingularity) {
  // Middle angle 0 and 1e-15 ... 1e-3 from each singular value, every sequence, with first and
  // third random or special. Round trip within 1e-13 (within the tolerance when singular),
  // distance_to_singularity = delta, and the middle angle exact at the singularity.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::vector<double> deltas = {0.0};
  for (int e = -15; e <= -3; ++e) deltas.push_back(std::pow(10.0, e));
  deltas.push_back(kDefaultSingularityTolerance);
  deltas.push_back(std::nextafter(kDefaultSingularityTolerance, 1.0));
  std::vector<std::pair<double, double>> outer = {
      {0.0, 0.0}, {kPi, 0.0}, {-kPi, kPi}, {kPi / 2, -kPi / 2}, {0.3, 2.0}};
  for (int n = 0; n < 6; ++n) outer.push_back({u(rng), u(rng)});
  const double tol = kDefaultSingularityTolerance;
  int singular_count = 0, regular_count = 0;
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (double mid : singular_middles(s)) {
      for (double delta : deltas) {
        // Step from the singularity into the canonical range (and out of it, for TB/proper
        // middles that have both sides inside the range).
        const double inward = (mid > 0.0 || (s.proper() && mid == kPi)) ? -1.0 : 1.0;
        for (const auto& [a, c] : outer) {
          const Vector3 angles(a, mid + inward * delta, c);
          const Matrix3 R = euler_to_matrix(angles, s);
          const EulerSolution sol = matrix_to_euler(R, s);
          const std::string ctx =
              std::string(name) + " mid=" + std::to_string(mid) + " delta=" + std::to_string(delta);
          expect_canonical_ranges(sol.canonical, s, ctx);
          const Matrix3 Rc = euler_to_matrix(sol.canonical, s);
          EXPECT_LT(orthonormality_error(Rc), 1e-14) << ctx;
          // distance_to_singularity is the middle angle's distance (relative accuracy) and the
          // geodesic distance to the singular rotation with the same first and third angles.
          const double d_true = true_distance(mid, angles[1]);
          EXPECT_NEAR(sol.distance_to_singularity, d_true, 1e-15 * d_true + 1e-19) << ctx;  // ld pi
          const Matrix3 S = euler_to_matrix(Vector3(a, mid, c), s);
          EXPECT_NEAR(distance(R, S), std::abs(angles[1] - mid), 4e-16 + 1e-12 * delta) << ctx;
          EXPECT_EQ(sol.singular, sol.distance_to_singularity <= tol) << ctx;
          if (sol.singular) {
            ++singular_count;
            EXPECT_EQ(sol.canonical[1], s.proper() ? mid : mid) << ctx;  // exactly singular
            EXPECT_EQ(sol.canonical[2], 0.0) << ctx;
            EXPECT_FALSE(sol.alternate) << ctx;
            ASSERT_TRUE(sol.family) << ctx;
            EXPECT_LE(distance(Rc, R), sol.distance_to_singularity + 1e-15) << ctx;
          } else {
            ++regular_count;
            EXPECT_LT(distance(Rc, R), 1e-13) << ctx;
            EXPECT_NEAR(sol.canonical[1], angles[1], 4.5e-16) << ctx;  // stable middle angle
            ASSERT_TRUE(sol.alternate);
            EXPECT_LT(distance(euler_to_matrix(*sol.alternate, s), R), 1e-13) << ctx;
          }
        }
      }
    }
  }
  EXPECT_GT(singular_count, 1000);
  EXPECT_GT(regular_count, 1000);
}

TEST(Euler, SingularFamilyFixesTheRightCombination) {
  // At the singularity R(first + t, mid, third +- t) = R for every t, with the sign given by the
  // family; the value is the input's combination mod 2 pi.
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (double mid : singular_middles(s)) {
      for (int n = 0; n < 20; ++n) {
        const double a = u(rng), c = u(rng);
        const Matrix3 R = euler_to_matrix({a, mid, c}, s);
        const EulerSolution sol = matrix_to_euler(R, s);
        ASSERT_TRUE(sol.singular) << name;
        ASSERT_TRUE(sol.family) << name;
        // Only 0 is exactly singular as a double; at pi and +-pi/2 R is off by sin(pi_double).
        EXPECT_NEAR(sol.distance_to_singularity, true_distance(mid, mid), 1e-19) << name;
        const bool plus = sol.family->combination == Combination::FirstPlusThird;
        const double sign = plus ? 1.0 : -1.0;
        EXPECT_NEAR(wrap(sol.family->value - (a + sign * c)), 0.0, 1e-14) << name << " " << mid;
        EXPECT_NEAR(sol.family->value, sol.canonical[0], 0.0);
        EXPECT_LE(std::abs(sol.family->value), kPi);
        for (double t : {-2.0, 0.7, 3.0}) {
          const Vector3 member(sol.family->value - sign * t, mid, t);
          EXPECT_LT(distance(euler_to_matrix(member, s), R), 1e-14) << name << " " << mid;
        }
        // The other combination is not fixed.
        const Vector3 wrong(sol.family->value + sign * 1.0, mid, 1.0);
        EXPECT_GT(distance(euler_to_matrix(wrong, s), R), 1.0) << name;
      }
    }
  }
}

TEST(Euler, ToleranceIsAParameter) {
  const Sequence s = parse_sequence("ZYZ");
  const Matrix3 R = euler_to_matrix({0.3, 1e-6, 0.5}, s);
  EXPECT_FALSE(matrix_to_euler(R, s).singular);
  const EulerSolution loose = matrix_to_euler(R, s, 1e-5);
  EXPECT_TRUE(loose.singular);
  EXPECT_NEAR(loose.family->value, 0.8, 1e-6);
  EXPECT_FALSE(matrix_to_euler(euler_to_matrix({0.3, 1e-15, 0.5}, s), s, 0.0).singular);
  EXPECT_TRUE(matrix_to_euler(euler_to_matrix({0.3, 0.0, 0.5}, s), s, 0.0).singular);
}

TEST(Euler, AxisAlignedAndQuarterTurns) {
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (const Matrix3& R : cube_rotations()) {
      const EulerSolution sol = matrix_to_euler(R, s);
      expect_canonical_ranges(sol.canonical, s, std::string(name));
      EXPECT_LE(distance(euler_to_matrix(sol.canonical, s), R), 1e-15) << name;
      if (sol.singular) {
        EXPECT_EQ(sol.distance_to_singularity, 0.0);
      }
      // Multiples of 90 degrees give multiples of 90 degrees, to the last bit or close.
      for (int k = 0; k < 3; ++k) {
        const double q = sol.canonical[k] / (kPi / 2);
        EXPECT_NEAR(q, std::round(q), 1e-15) << name;
      }
    }
  }
}

TEST(Euler, RateJacobianMatchesNumericalDerivative) {
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  const double h = 1e-6;
  for (std::string_view name : all_sequence_names()) {
    const Sequence s = parse_sequence(name);
    for (int n = 0; n < 20; ++n) {
      const Vector3 a(u(rng), u(rng), u(rng)), rates(u(rng), u(rng), u(rng));
      const Matrix3 Rp = euler_to_matrix(a + h * rates, s), Rm = euler_to_matrix(a - h * rates, s);
      const Matrix3 R = euler_to_matrix(a, s);
      // hat(omega_world) = dR/dt R^T, hat(omega_body) = R^T dR/dt.
      const Vector3 w_world = (log(Rp * R.transpose()) - log(Rm * R.transpose())) / (2 * h);
      const Vector3 w_body = (log(R.transpose() * Rp) - log(R.transpose() * Rm)) / (2 * h);
      EXPECT_EIGEN_NEAR(euler_rate_jacobian_world(a, s) * rates, w_world, 1e-8) << name;
      EXPECT_EIGEN_NEAR(euler_rate_jacobian_body(a, s) * rates, w_body, 1e-8) << name;
      const RateJacobianInfo info = analyze_rate_jacobian(euler_rate_jacobian_body(a, s));
      const double closed = s.proper() ? std::abs(std::sin(a[1])) : std::abs(std::cos(a[1]));
      EXPECT_NEAR(std::abs(info.determinant), closed, 1e-15) << name;
      EXPECT_NEAR(analyze_rate_jacobian(euler_rate_jacobian_world(a, s)).determinant,
                  info.determinant, 1e-15);
      EXPECT_GE(info.condition_number, 1.0);
    }
    // At the singularity the Jacobian drops rank: det 0, condition number huge or infinite.
    const double mid = s.proper() ? 0.0 : kPi / 2;
    const RateJacobianInfo info =
        analyze_rate_jacobian(euler_rate_jacobian_world(Vector3(0.3, mid, -0.4), s));
    EXPECT_NEAR(info.determinant, 0.0, 1e-16) << name;
    EXPECT_GT(info.condition_number, 1e15) << name;
  }
}
