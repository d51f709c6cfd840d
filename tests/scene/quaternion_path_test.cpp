// The quaternion_path element and the quaternion-double-cover figure: the stereographic chart of
// S³, the continuous lift of a rotation to its unit quaternion, and the figure's markers, frame
// and caption agreeing with so3 (issue 8, items 1 and 3).
#include "primitives_of.hpp"
#include "scene_error_of.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/quaternion_path.hpp"
#include "so3/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace rotviz::scene {
namespace {

constexpr double kTolerance = 1e-12;

so3::Quaternion unit_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return so3::normalize({n(rng), n(rng), n(rng), n(rng)});
}

// The inverse stereographic projection from P = (0, n), written out here independently of the
// chart: q = (2 x + (|x|² − 1) P) / (|x|² + 1) with x = x₁E₁ + x₂E₂ + x₃E₃ ∈ P⊥.
so3::Quaternion unproject(const Eigen::Vector3d& x, const Eigen::Vector3d& n,
                          const Eigen::Vector3d& e2, const Eigen::Vector3d& e3) {
  const double s = x.squaredNorm();
  const Eigen::Vector3d v = (2 * (x[1] * e2 + x[2] * e3) + (s - 1) * n) / (s + 1);
  return {2 * x[0] / (s + 1), v.x(), v.y(), v.z()};
}

bool same_color(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

double distance(const so3::Quaternion& a, const so3::Quaternion& b) {
  return (a.coeffs() - b.coeffs()).norm();
}

TEST(StereographicChart, PoleIGivesThePictureAxes1JK) {
  const StereographicChart chart(Eigen::Vector3d::UnitX());
  EXPECT_LT((chart.project({1, 0, 0, 0}) - Eigen::Vector3d(1, 0, 0)).norm(), kTolerance);
  EXPECT_LT((chart.project({-1, 0, 0, 0}) - Eigen::Vector3d(-1, 0, 0)).norm(), kTolerance);
  EXPECT_LT((chart.project({0, 0, 1, 0}) - Eigen::Vector3d(0, 1, 0)).norm(), kTolerance);
  EXPECT_LT((chart.project({0, 0, 0, 1}) - Eigen::Vector3d(0, 0, 1)).norm(), kTolerance);
  // −i, the antipode of the pole, is the picture's origin.
  EXPECT_LT(chart.project({0, -1, 0, 0}).norm(), kTolerance);
}

TEST(StereographicChart, IsTheInverseOfTheTextbookFormulaForRandomPoles) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const StereographicChart chart(n);
    // The chart's basis from the images of i, j, k: σ((0, a)) = (0, a·e₂, a·e₃) / (1 − a·n).
    Eigen::Vector3d e2, e3;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d img = chart.project({0, a.x(), a.y(), a.z()});
      EXPECT_NEAR(img.x(), 0.0, kTolerance);
      e2[k] = img.y() * (1 - n[k]);
      e3[k] = img.z() * (1 - n[k]);
    }
    EXPECT_NEAR(e2.norm(), 1.0, 1e-12);
    EXPECT_NEAR(e2.dot(n), 0.0, 1e-12);
    EXPECT_LT((e3 - n.cross(e2)).norm(), 1e-12);  // (n, e₂, e₃) right-handed
    const so3::Quaternion q = unit_quaternion(rng);
    const Eigen::Vector3d x = chart.project(q);
    EXPECT_NEAR(x.squaredNorm(), (1 + q.vec().dot(n)) / (1 - q.vec().dot(n)),
                1e-9 * (1 + x.squaredNorm()));
    EXPECT_LT(distance(unproject(x, n, e2, e3), q), 1e-9);
  }
}

// The figure at frame f with the axis u and total angle θ₁.
struct DoubleCover {
  Scene scene;
  so3::Quaternion q, antipode;  // read back from the markers through the inverse projection
  Eigen::Matrix3d body;         // the body frame's arrows as columns
};

DoubleCover double_cover(const Eigen::Vector3d& axis, double angle, int frame) {
  const SceneDescription d = load_scene("quaternion-double-cover");
  ParameterSet params(d.parameters);
  params.set("axis", ParameterValue(axis));
  params.set("angle", ParameterValue(angle));
  DoubleCover out{evaluate(d, params, frame), {}, {}, Eigen::Matrix3d::Zero()};
  // The picture sits at (−3, 0, 0), radius 1, pole i (the preset's element).
  const Eigen::Vector3d center(-3, 0, 0), n = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e2 = Eigen::Vector3d::UnitY(), e3 = Eigen::Vector3d::UnitZ();
  int found = 0;
  for (const Sphere& m : all_of<Sphere>(out.scene.primitives)) {
    if (std::abs(m.radius - 3.5 * 0.014) > 1e-12) continue;
    const so3::Quaternion q = unproject(m.center - center, n, e2, e3);
    if (same_color(m.color, parse_color("warning"))) out.q = q, ++found;
    if (same_color(m.color, parse_color("point"))) out.antipode = q, ++found;
  }
  EXPECT_EQ(found, 2) << "the q and −q markers";
  int column = 0;
  for (const Arrow& a : all_of<Arrow>(out.scene.primitives)) {
    if (a.origin.norm() < kTolerance && std::abs(a.vector.norm() - 1) < 1e-9 && column < 3) {
      out.body.col(column++) = a.vector;
    }
  }
  EXPECT_EQ(column, 3) << "the body frame's three arrows";
  return out;
}

// θ = 360°: the body is back at the identity, but q is −1; θ = 720°: q is 1 again.
TEST(QuaternionDoubleCover, OneTurnReachesMinusOneAndTwoTurnsReturnToOne) {
  const SceneDescription d = load_scene("quaternion-double-cover");
  const ParameterSet defaults(d.parameters);
  const int still = still_frame(d, defaults), last = frame_count(d, defaults) - 1;
  const DoubleCover half = double_cover(Eigen::Vector3d::UnitZ(), 4 * M_PI, still);
  EXPECT_LT(distance(half.q, {-1, 0, 0, 0}), 1e-12);
  EXPECT_LT(distance(half.antipode, {1, 0, 0, 0}), 1e-12);
  EXPECT_LT((half.body - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const DoubleCover whole = double_cover(Eigen::Vector3d::UnitZ(), 4 * M_PI, last);
  EXPECT_LT(distance(whole.q, {1, 0, 0, 0}), 1e-12);
  EXPECT_LT((whole.body - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_TRUE(contains(half.scene.caption, "θ = 360°")) << half.scene.caption;
  EXPECT_TRUE(contains(half.scene.caption, "(-1.00, 0.00 u)")) << half.scene.caption;
}

// For random axes, angles and frames: the q marker is so3's continuous q = (cos θ/2, u sin θ/2)
// (from_rotvec, no canonical sign), −q is its antipode, and both give the body frame's R.
TEST(QuaternionDoubleCover, MarkersAreTheLibrarysQuaternionAndBothGiveTheBodyFrame) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> angle(-4 * M_PI, 4 * M_PI);
  std::uniform_int_distribution<int> frame(0, 144);
  for (int i = 0; i < 40; ++i) {
    Eigen::Vector3d u(0.4 * g(rng), g(rng), g(rng));  // away from the pole i
    u.normalize();
    if (std::abs(u.x()) > 0.9) continue;
    const double theta1 = angle(rng);
    const int f = frame(rng);
    const double theta = theta1 * f / 144.0;
    const DoubleCover c = double_cover(u, theta1, f);
    const so3::Quaternion expected = so3::from_rotvec(theta * u);
    EXPECT_LT(distance(c.q, expected), 1e-9) << "θ = " << theta;
    EXPECT_LT(distance(c.antipode, {-expected.w, -expected.x, -expected.y, -expected.z}), 1e-9);
    EXPECT_LT((so3::to_matrix(c.q) - c.body).norm(), 1e-9);
    EXPECT_LT((so3::to_matrix(c.antipode) - c.body).norm(), 1e-9);
    // The caption's numbers are the marker's w and its vector part along u (a value that rounds
    // to zero is printed without a sign).
    auto two_places = [](double x) { return std::abs(x) < 0.005 ? 0.0 : x; };
    char numbers[64];
    std::snprintf(numbers, sizeof numbers, "(%.2f, %.2f u)", two_places(c.q.w),
                  two_places(c.q.vec().dot(u)));
    EXPECT_TRUE(contains(c.scene.caption, numbers)) << c.scene.caption << " vs " << numbers;
  }
}

TEST(QuaternionPath, AnAxisThroughThePoleAndAMatrixRotationAreRefused) {
  const SceneDescription d = load_scene("quaternion-double-cover");
  ParameterSet params(d.parameters);
  params.set("axis", ParameterValue(Eigen::Vector3d(1, 0, 0.01)));
  EXPECT_TRUE(contains(error_of([&] { evaluate(d, params, 72); }),
                       "passes within"));
  const SceneDescription m = parse_scene(R"({"name": "m", "elements": [{"type": "quaternion_path",
      "rotation": {"euler": {"seq": "ZYZ", "angles": [0, "t", 0]}}}]})",
                                         "m.json");
  EXPECT_TRUE(contains(error_of([&] { evaluate(m, ParameterSet(m.parameters), 0); }),
                       "rotvec, axis_angle, quat"));
}

// The pole guard at its threshold: a constant q with q·P = 1 − d is drawn for d = kMinPoleDistance
// and refused just below it, whichever of q and −q is the nearer.
TEST(QuaternionPath, PoleDistanceThresholdIsExact) {
  auto scene_at = [](double x) {
    const double w = std::sqrt(1 - x * x);
    char json[512];
    std::snprintf(json, sizeof json,
                  R"({"name": "p", "elements": [{"type": "quaternion_path", "samples": 2,
                      "rotation": {"quat": [%.17g, %.17g, 0, 0]}}]})",
                  w, x);
    return parse_scene(json, "p.json");
  };
  for (double sign : {1.0, -1.0}) {
    const SceneDescription ok = scene_at(sign * (1 - kMinPoleDistance));
    EXPECT_NO_THROW(evaluate(ok, ParameterSet(ok.parameters), 0));
    const SceneDescription near = scene_at(sign * (1 - 0.999 * kMinPoleDistance));
    EXPECT_TRUE(contains(error_of([&] { evaluate(near, ParameterSet(near.parameters), 0); }),
                         "passes within"));
  }
}

}  // namespace
}  // namespace rotviz::scene
