// The readout panel: every number is read back out of the text and checked against values
// computed here with Eigen (AngleAxis, Quaternion, products of elementary rotations), and against
// the so3 library the panel is meant to quote; the gimbal-lock warning at its threshold and at
// the exact singularity; angle 0 and angle π.
#include "scene/readout.hpp"
#include "so3/axis_angle.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <vector>

namespace rotviz::scene {
namespace {

constexpr double kDeg = M_PI / 180.0;
// Printed precision: angles with 1 decimal (half a unit: 0.05°), other numbers with 3.
constexpr double kAngleTol = 0.05 + 1e-9;
constexpr double kNumberTol = 0.0005 + 1e-9;

// The numbers of a line, in order, with U+2212 read as a minus and ° dropped.
std::vector<double> numbers(std::string line) {
  for (std::size_t at; (at = line.find("\u2212")) != std::string::npos;) line.replace(at, 3, "-");
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), number);
       it != std::sregex_iterator(); ++it) {
    out.push_back(std::stod(it->str()));
  }
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The line starting with `prefix`; a test failure and "" if there is none.
std::string line_of(const Readout& r, const std::string& prefix) {
  for (const std::string& l : r.lines) {
    if (starts_with(l, prefix)) return l;
  }
  ADD_FAILURE() << "no line starting with '" << prefix << "'";
  return "";
}

Eigen::Matrix3d elementary(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// The sequence's matrix written out with Eigen: intrinsic R = R₁(a) R₂(b) R₃(c) in letter order,
// extrinsic R = R₃(c) R₂(b) R₁(a) (design.md's conventions).
Eigen::Matrix3d euler_matrix(const Eigen::Vector3d& a, const so3::Sequence& s) {
  const Eigen::Matrix3d r0 = elementary(s.axes[0], a[0]), r1 = elementary(s.axes[1], a[1]),
                        r2 = elementary(s.axes[2], a[2]);
  return s.intrinsic ? Eigen::Matrix3d(r0 * r1 * r2) : Eigen::Matrix3d(r2 * r1 * r0);
}

// The three angles of "(a°, b°, c°)" at the end of a line, in radians.
Eigen::Vector3d angles_of(const std::string& line) {
  const std::vector<double> n = numbers(line.substr(line.rfind('(')));
  EXPECT_EQ(n.size(), 3u) << line;
  if (n.size() != 3) return Eigen::Vector3d::Zero();
  return Eigen::Vector3d(n[0], n[1], n[2]) * kDeg;
}

double middle_distance(double b, const so3::Sequence& s) {
  return s.proper() ? std::min(std::abs(b), std::abs(M_PI - std::abs(b)))
                    : std::abs(0.5 * M_PI - std::abs(b));
}

// Checks every line of the panel of R against Eigen and against so3.
void check_panel(const Eigen::Matrix3d& R, const so3::Sequence& seq) {
  SCOPED_TRACE("sequence " + seq.name());
  const Readout r = make_readout(R, seq);
  ASSERT_GE(r.lines.size(), 8u);
  EXPECT_EQ(r.lines[0], "Rotation matrix R");
  for (const std::string& l : r.lines) {
    EXPECT_EQ(l.find("\u22120.000"), std::string::npos) << "negative zero in: " << l;
    EXPECT_FALSE(std::regex_search(l, std::regex("-[0-9]"))) << "ASCII minus, not U+2212: " << l;
  }

  // The matrix, row by row.
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> row = numbers(r.lines[1 + i]);
    ASSERT_EQ(row.size(), 3u) << r.lines[1 + i];
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(row[j], R(i, j), kNumberTol) << r.lines[1 + i];
  }

  // Euler angles: printed to 0.05° each, so R(angles) is within 3 · 0.05° of R per entry
  // (each elementary rotation is 1-Lipschitz in its angle in the operator norm).
  const std::string euler = line_of(r, "Euler " + seq.name() + "  (φ, θ, ψ) = ");
  const Eigen::Vector3d canonical = angles_of(euler);
  const double rebuild_tol = 3 * kAngleTol * kDeg;
  EXPECT_LE((euler_matrix(canonical, seq) - R).cwiseAbs().maxCoeff(), rebuild_tol) << euler;
  const double lo = seq.proper() ? 0.0 : -0.5 * M_PI, hi = seq.proper() ? M_PI : 0.5 * M_PI;
  EXPECT_GE(canonical[1], lo - kAngleTol * kDeg) << euler;
  EXPECT_LE(canonical[1], hi + kAngleTol * kDeg) << euler;
  const so3::EulerSolution e = so3::matrix_to_euler(R, seq);
  const bool exactly_singular = e.singular;
  if (!exactly_singular) {  // elsewhere first and third angle are unique up to the branch
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(canonical[k], e.canonical[k], kAngleTol * kDeg);
    const std::string other = line_of(r, "  other branch  ");
    const Eigen::Vector3d alt = angles_of(other);
    EXPECT_LE((euler_matrix(alt, seq) - R).cwiseAbs().maxCoeff(), rebuild_tol) << other;
    // The other branch's middle angle: −b (proper) or π − b (Tait–Bryan), here b ≠ singular.
    const double alt_middle = seq.proper() ? -canonical[1] : M_PI - canonical[1];
    const double wrapped = std::remainder(alt[1] - alt_middle, 2 * M_PI);
    EXPECT_NEAR(wrapped, 0.0, 2 * kAngleTol * kDeg) << other;
  } else {
    // Any φ, ψ with the stated combination gives R, with θ at its singular value.
    const std::string family = line_of(r, "  any φ, ψ with φ ");
    const std::vector<double> v = numbers(family);
    ASSERT_EQ(v.size(), 1u) << family;
    const bool plus = family.find("φ + ψ") != std::string::npos;
    EXPECT_TRUE(plus || family.find("φ \u2212 ψ") != std::string::npos) << family;
    for (double phi : {-2.0, 0.3, 1.7}) {
      const double psi = plus ? v[0] * kDeg - phi : phi - v[0] * kDeg;
      const Eigen::Vector3d a(phi, canonical[1], psi);
      EXPECT_LE((euler_matrix(a, seq) - R).cwiseAbs().maxCoeff(), 3 * kAngleTol * kDeg) << family;
    }
  }

  // Axis-angle, rotation vector and quaternion against Eigen's.
  const Eigen::AngleAxisd aa(R);
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z());
  const std::string axis_line = line_of(r, "Axis-angle  ");
  const std::vector<double> qn = numbers(line_of(r, "Quaternion  (w, x, y, z) = "));
  const std::vector<double> w = numbers(line_of(r, "Rotation vector  φu = "));
  ASSERT_EQ(qn.size(), 4u);
  ASSERT_EQ(w.size(), 3u);
  const Eigen::Vector4d printed_q(qn[0], qn[1], qn[2], qn[3]);
  const Eigen::Vector3d printed_w(w[0], w[1], w[2]);
  const bool at_pi = std::abs(aa.angle() - M_PI) < 1e-12;
  // At π the axis and the quaternion's sign are both ambiguous (u ~ −u, q ~ −q at w = 0).
  auto near_up_to_sign = [&](const auto& printed, const auto& expected, double tol) {
    const double d = (printed - expected).cwiseAbs().maxCoeff();
    const double flipped = (printed + expected).cwiseAbs().maxCoeff();
    return (at_pi ? std::min(d, flipped) : d) <= tol;
  };
  EXPECT_TRUE(near_up_to_sign(printed_q, wxyz, kNumberTol))
      << "printed " << printed_q.transpose() << ", Eigen " << wxyz.transpose();
  EXPECT_TRUE(near_up_to_sign(printed_w, Eigen::Vector3d(aa.angle() * aa.axis()), kNumberTol))
      << "printed " << printed_w.transpose() << ", Eigen " << (aa.angle() * aa.axis()).transpose();
  EXPECT_LE((printed_w - so3::log(R)).cwiseAbs().maxCoeff(), kNumberTol);
  const so3::Quaternion sq = so3::canonical(so3::from_matrix(R));
  EXPECT_LE((printed_q - Eigen::Vector4d(sq.w, sq.x, sq.y, sq.z)).cwiseAbs().maxCoeff(),
            kNumberTol);
  if (aa.angle() < 1e-12) {
    EXPECT_EQ(axis_line, "Axis-angle  φ = 0°, any axis u");
  } else {
    const std::vector<double> u = numbers(axis_line);
    ASSERT_EQ(u.size(), 4u) << axis_line;
    EXPECT_TRUE(near_up_to_sign(Eigen::Vector3d(u[0], u[1], u[2]), aa.axis(), kNumberTol))
        << axis_line << " vs Eigen axis " << aa.axis().transpose();
    EXPECT_NEAR(u[3] * kDeg, aa.angle(), kAngleTol * kDeg) << axis_line;
    EXPECT_EQ(axis_line.find("±") != std::string::npos, at_pi) << axis_line;
  }

  // The warning: within kReadoutWarnWithin of the singular middle angle, the distance quoted;
  // at so3's tolerance "Gimbal lock" with the combination that is determined.
  const double distance = middle_distance(canonical[1], seq);
  if (exactly_singular) {
    const bool plus = line_of(r, "  any φ, ψ with φ ").find("φ + ψ") != std::string::npos;
    EXPECT_EQ(r.warning, std::string("Gimbal lock: θ is singular, only φ ") +
                             (plus ? "+" : "\u2212") + " ψ is determined");
  } else if (distance < kReadoutWarnWithin - 0.1 * kDeg) {
    EXPECT_TRUE(starts_with(r.warning, "Near gimbal lock: θ is ")) << r.warning;
    const std::vector<double> d = numbers(r.warning);
    ASSERT_EQ(d.size(), 1u) << r.warning;
    EXPECT_NEAR(d[0] * kDeg, distance, 2 * kAngleTol * kDeg) << r.warning;
  } else if (distance > kReadoutWarnWithin + 0.1 * kDeg) {
    EXPECT_EQ(r.warning, "") << "distance " << distance / kDeg << "°";
  }
}

std::vector<so3::Sequence> sequences() {
  std::vector<so3::Sequence> out;
  for (const char* name : {"ZYZ", "XYZ", "ZYX", "xyz", "zxz", "yzy"}) {
    out.push_back(so3::parse_sequence(name));
  }
  return out;
}

TEST(Readout, ThresholdIsTenDegrees) {
  EXPECT_NEAR(kReadoutWarnWithin, 10 * kDeg, 1e-15);
}

TEST(Readout, RandomRotationsAgreeWithEigen) {
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> normal;
  for (int n = 0; n < 40; ++n) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    q.normalize();
    for (const so3::Sequence& s : sequences()) check_panel(q.toRotationMatrix(), s);
  }
}

TEST(Readout, IdentityAndAngleZero) {
  for (const so3::Sequence& s : sequences()) check_panel(Eigen::Matrix3d::Identity(), s);
  const Readout r = make_readout(Eigen::Matrix3d::Identity(), so3::parse_sequence("XYZ"));
  EXPECT_EQ(line_of(r, "Axis-angle"), "Axis-angle  φ = 0°, any axis u");
  EXPECT_EQ(line_of(r, "Quaternion"), "Quaternion  (w, x, y, z) = (1.000, 0.000, 0.000, 0.000)");
  EXPECT_EQ(line_of(r, "Rotation vector"), "Rotation vector  φu = (0.000, 0.000, 0.000)");
  // A rotation by −1e-9: entries of −1e-9 print as 0.000, never −0.000 (checked in check_panel).
  check_panel(elementary(2, -1e-9), so3::parse_sequence("ZYX"));
}

// "distance": true adds the middle angle's distance to its singular value (a trajectory's
// readout): 90° − 30° for ZYX with pitch 30°, 40° for ZYZ with θ = 40°; off by default.
TEST(Readout, DistanceToTheSingularityOnRequest) {
  const so3::Sequence zyx = so3::parse_sequence("ZYX"), zyz = so3::parse_sequence("ZYZ");
  const Eigen::Vector3d a(0.4, 30 * M_PI / 180, -1.1);
  EXPECT_EQ(line_of(make_readout(euler_matrix(a, zyx), zyx, true), "  θ from singular"),
            "  θ from singular  60.0°");
  const Eigen::Vector3d b(0.4, 40 * M_PI / 180, -1.1);
  EXPECT_EQ(line_of(make_readout(euler_matrix(b, zyz), zyz, true), "  θ from singular"),
            "  θ from singular  40.0°");
  for (const std::string& line : make_readout(euler_matrix(a, zyx), zyx).lines)
    EXPECT_EQ(line.find("from singular"), std::string::npos) << line;
}

TEST(Readout, AnglePi) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                    Eigen::Vector3d(1, 1, 1).normalized()};
  for (int n = 0; n < 5; ++n)
    axes.emplace_back(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
  for (const Eigen::Vector3d& u : axes) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI, u).toRotationMatrix();
    for (const so3::Sequence& s : sequences()) check_panel(R, s);
    const std::string a = line_of(make_readout(R, so3::parse_sequence("ZYZ")), "Axis-angle  ");
    EXPECT_NE(a.find("u = ±("), std::string::npos) << a;
    EXPECT_NE(a.find("φ = 180.0°"), std::string::npos) << a;
  }
}

// Middle angles at distance d from the singular value, d on both sides of the 10° threshold,
// down to 1e-6 (near, still unique) and exactly 0 (singular).
TEST(Readout, NearAndAtTheSingularity) {
  for (const so3::Sequence& s : sequences()) {
    const double singular = s.proper() ? 0.0 : 0.5 * M_PI;
    const double away = s.proper() ? 1.0 : -1.0;
    for (double d_deg : {30.0, 10.3, 9.7, 5.0, 1.0, 0.01}) {
      const double d = d_deg * kDeg;
      const Eigen::Matrix3d R = euler_matrix({0.4, singular + away * d, -1.1}, s);
      check_panel(R, s);
      const Readout r = make_readout(R, s);
      EXPECT_EQ(r.warning.empty(), d > kReadoutWarnWithin) << s.name() << " d " << d_deg << "°";
      EXPECT_EQ(r.warning.find("Gimbal lock"), std::string::npos) << r.warning;
    }
    // 1e-6 rad from the singularity: warned, and still two branches (not "singular").
    const Readout tiny = make_readout(euler_matrix({0.4, singular + away * 1e-6, -1.1}, s), s);
    EXPECT_TRUE(starts_with(tiny.warning, "Near gimbal lock: θ is 0.0° from")) << tiny.warning;
    // Exactly singular: θ at 0 or π (proper), ±π/2 (Tait–Bryan).
    for (double middle : s.proper() ? std::vector<double>{0.0, M_PI}
                                    : std::vector<double>{0.5 * M_PI, -0.5 * M_PI}) {
      const Eigen::Matrix3d R = euler_matrix({0.4, middle, -1.1}, s);
      check_panel(R, s);
      const Readout r = make_readout(R, s);
      EXPECT_TRUE(starts_with(r.warning, "Gimbal lock: θ is singular"))
          << s.name() << " " << r.warning;
    }
  }
}

// ZYZ at θ = 0 is Rz(φ + ψ): the sum is determined; at θ = π, Rz(φ) Ry(π) Rz(ψ) = Rz(φ − ψ) Ry(π):
// the difference.
TEST(Readout, SingularWarningNamesTheFamily) {
  const so3::Sequence zyz = so3::parse_sequence("ZYZ");
  const Readout r0 = make_readout(euler_matrix({0.4, 0.0, -1.1}, zyz), zyz);
  EXPECT_EQ(r0.warning, "Gimbal lock: θ is singular, only φ + ψ is determined");
  const std::vector<double> sum = numbers(line_of(r0, "  any φ, ψ with φ + ψ = "));
  ASSERT_EQ(sum.size(), 1u);
  EXPECT_NEAR(sum[0], (0.4 - 1.1) / kDeg, kAngleTol);
  const Readout rpi = make_readout(euler_matrix({0.4, M_PI, -1.1}, zyz), zyz);
  EXPECT_EQ(rpi.warning, "Gimbal lock: θ is singular, only φ \u2212 ψ is determined");
  const std::vector<double> diff = numbers(line_of(rpi, "  any φ, ψ with φ \u2212 ψ = "));
  ASSERT_EQ(diff.size(), 1u);
  EXPECT_NEAR(diff[0], (0.4 + 1.1) / kDeg, kAngleTol);
}

}  // namespace
}  // namespace rotviz::scene
