// Issue 3 item 7: on 1e5 uniformly random rotations and on the adversarial sets, every round
// trip reconstructs R within 1e-13 (geodesic angle; a singular Euler solution within its
// distance to the singularity <= tolerance), every produced matrix is orthonormal within 1e-14
// (||R^T R - I||_F), and every angle lies in its canonical range. The largest errors seen are
// printed, and quoted in docs/benchmarks.md.
#include "cases.hpp"
#include "so3/axis_angle.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace rotviz::so3;
using namespace rotviz::so3::testing;

namespace {

constexpr double kRoundTrip = 1e-13;
constexpr double kOrthonormal = 1e-14;

struct Stats {
  double max_round_trip = 0;       // non-singular round trips, all kinds
  double max_singular_excess = 0;  // singular Euler: error - distance_to_singularity
  double max_orthonormality = 0;
  long conversions = 0;
  long singular = 0;
  int failures = 0;

  void fail(const std::string& what) {
    if (++failures <= 20) ADD_FAILURE() << what;
  }
  void round_trip(double err, const std::string& what) {
    max_round_trip = std::max(max_round_trip, err);
    ++conversions;
    if (!(err <= kRoundTrip)) fail(what + ": round trip " + std::to_string(err));
  }
  void produced(const Matrix3& R, const std::string& what) {
    const double e = orthonormality_error(R);
    max_orthonormality = std::max(max_orthonormality, e);
    if (!(e <= kOrthonormal) || !(R.determinant() > 0)) fail(what + ": not orthonormal");
  }
  void in_range(bool ok, const std::string& what) {
    if (!ok) fail(what + ": angle out of its canonical range");
  }
  void print(const char* name) const {
    std::printf(
        "[%s] %ld conversions (%ld singular): max round trip %.3g rad, max singular "
        "excess %.3g rad, max ||R^T R - I||_F %.3g\n",
        name, conversions, singular, max_round_trip, max_singular_excess, max_orthonormality);
  }
};

std::vector<Sequence> all_sequences() {
  std::vector<Sequence> s;
  for (std::string_view n : all_sequence_names()) s.push_back(parse_sequence(n));
  return s;
}

// Every representation of R and back.
void check_all(const Matrix3& R, const std::vector<Sequence>& seqs, Stats& st) {
  const Quaternion q = from_matrix(R);
  const Matrix3 Rq = to_matrix(q);
  st.produced(Rq, "quat");
  st.round_trip(distance(Rq, R), "quat");
  st.in_range(q.w >= 0.0, "quat w");

  const Vector3 r = log(R);
  const Matrix3 Rr = exp(r);
  st.produced(Rr, "rotvec");
  st.round_trip(distance(Rr, R), "rotvec");
  st.in_range(r.norm() <= kPi, "rotvec norm");

  const AxisAngle aa = to_axis_angle(R);
  st.in_range(aa.angle >= 0.0 && aa.angle <= kPi, "axis-angle angle");
  const Matrix3 Ra = aa.axis ? rot(*aa.axis, aa.angle) : Matrix3::Identity();
  st.produced(Ra, "axis-angle");
  st.round_trip(distance(Ra, R), "axis-angle");
  if (aa.alternate_axis) st.round_trip(distance(rot(*aa.alternate_axis, aa.angle), R), "alt axis");

  for (const Sequence& s : seqs) {
    const EulerSolution sol = matrix_to_euler(R, s);
    const Vector3& a = sol.canonical;
    const bool mid_ok =
        s.proper() ? (a[1] >= 0.0 && a[1] <= kPi) : (a[1] >= -kPi / 2 && a[1] <= kPi / 2);
    st.in_range(std::abs(a[0]) <= kPi && std::abs(a[2]) <= kPi && mid_ok, s.name());
    const Matrix3 Re = euler_to_matrix(a, s);
    st.produced(Re, s.name());
    const double err = distance(Re, R);
    if (sol.singular) {
      ++st.singular;
      ++st.conversions;
      const double excess = err - sol.distance_to_singularity;
      st.max_singular_excess = std::max(st.max_singular_excess, excess);
      if (!(sol.distance_to_singularity <= kDefaultSingularityTolerance) || !(excess <= 1e-15))
        st.fail(s.name() + ": singular round trip " + std::to_string(err));
      if (a[2] != 0.0 || !sol.family || sol.alternate) st.fail(s.name() + ": singular form");
    } else {
      st.round_trip(err, s.name());
      if (!sol.alternate) {
        st.fail(s.name() + ": no alternate");
        continue;
      }
      st.round_trip(distance(euler_to_matrix(*sol.alternate, s), R), s.name() + " alternate");
    }
  }
}

}  // namespace

TEST(Accuracy, HundredThousandRandomRotations) {
  std::mt19937_64 rng(2024);
  const std::vector<Sequence> seqs = all_sequences();
  Stats st;
  for (int n = 0; n < 100000; ++n) check_all(random_rotation(rng), seqs, st);
  st.print("random");
  EXPECT_EQ(st.failures, 0);
}

TEST(Accuracy, AdversarialAnglesNearZeroAndPi) {
  // Angles 0, 1e-15 ... 1e-6, pi - 1e-15 ... pi - 1e-6 and pi about many axes, entered as
  // rotation vectors, as axis-angle and as quaternions; each input kind round-trips too.
  std::mt19937_64 rng(7);
  const std::vector<Sequence> seqs = all_sequences();
  Stats st;
  std::vector<double> angles = small_angles();
  for (double a : near_pi_angles()) angles.push_back(a);
  for (const Vector3& u : test_axes(rng, 40)) {
    for (double phi : angles) {
      const Quaternion qa = from_axis_angle_input(u, phi);
      const Matrix3 R = to_matrix(qa);
      st.produced(R, "from axis-angle");
      check_all(R, seqs, st);
      const Quaternion qr = from_rotvec_input(phi * u);
      st.round_trip(distance(to_matrix(qr), R), "rotvec input");
      // Input kinds back to themselves.
      const AxisAngle aa = to_axis_angle(qa);
      const double d_angle = std::abs(aa.angle - std::abs(std::remainder(phi, 2 * kPi)));
      if (!(d_angle <= 5e-16)) st.fail("axis-angle angle " + std::to_string(d_angle));
    }
  }
  st.print("angles near 0 and pi");
  EXPECT_EQ(st.failures, 0);
}

TEST(Accuracy, AdversarialMiddleAnglesNearEverySingularity) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  const std::vector<Sequence> seqs = all_sequences();
  Stats st;
  std::vector<double> deltas = {0.0};
  for (int e = -15; e <= -3; ++e) {
    deltas.push_back(std::pow(10.0, e));
    deltas.push_back(3 * std::pow(10.0, e));
  }
  for (const Sequence& s : seqs) {
    const std::vector<double> mids =
        s.proper() ? std::vector<double>{0.0, kPi} : std::vector<double>{-kPi / 2, kPi / 2};
    for (double mid : mids) {
      for (double delta : deltas) {
        for (double side : {-1.0, 1.0}) {
          for (int n = 0; n < 4; ++n) {
            const double a = n == 0 ? 0.0 : u(rng), c = n == 1 ? kPi : u(rng);
            const Vector3 angles(a, mid + side * delta, c);
            const Matrix3 R = euler_to_matrix(angles, s);
            st.produced(R, "from euler");
            check_all(R, seqs, st);
          }
        }
      }
    }
  }
  st.print("middle angle near singularities");
  EXPECT_EQ(st.failures, 0);
}

TEST(Accuracy, AxisAlignedRotationsAndMultiplesOf90Degrees) {
  const std::vector<Sequence> seqs = all_sequences();
  Stats st;
  for (const Matrix3& R : cube_rotations()) check_all(R, seqs, st);
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = -8; k <= 8; ++k) check_all(rot_axis(axis, k * kPi / 4), seqs, st);
    for (double phi : {1e-15, 1e-8, 0.1, 1.0, kPi - 1e-8, kPi - 1e-15})
      check_all(rot_axis(axis, phi), seqs, st);
  }
  st.print("axis-aligned");
  EXPECT_EQ(st.failures, 0);
}
