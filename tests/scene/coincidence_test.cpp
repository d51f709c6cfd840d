// scene/coincidence: the depth biases of coincident primitives (the later one wins, translucent
// never over opaque) and the bounded work of finding them.
#include "scene/coincidence.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rotviz::scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A half circle of radius 1 about z in the xy plane, `n` points.
std::vector<Eigen::Vector3d> half_circle(int n) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double a = kPi * i / (n - 1);
    points.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  return points;
}

Tube tube(std::vector<Eigen::Vector3d> points, double radius, float alpha = 1.0f) {
  Tube t;
  t.points = std::move(points);
  t.radius = radius;
  t.color.a = alpha;
  return t;
}

TEST(CoincidenceBiases, LaterTubeWinsWithItsPointsReversed) {
  for (const int n : {16, 200}) {  // 200 x 200 points: through the segment grid
    std::vector<Eigen::Vector3d> reversed = half_circle(n);
    std::reverse(reversed.begin(), reversed.end());
    const std::vector<double> b =
        coincidence_biases({tube(half_circle(n), 0.02), tube(reversed, 0.02)});
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b[0], 0.0) << n;
    EXPECT_GT(b[1], 0.134 * 0.02) << n;  // beyond a 6-sided tube's facet depth error
  }
}

// The two centre lines 2e-12 apart on either side of y = 0, a boundary of every grid's cells:
// each point lies in another cell than all of the other curve's samples, and must still find it.
TEST(CoincidenceBiases, FoundAcrossACellBoundary) {
  std::vector<Eigen::Vector3d> below;
  for (int i = 0; i <= 50; ++i) below.emplace_back(0.02 * i, -1e-12, 0.0);
  Segment above;
  above.a = {0, 1e-12, 0};
  above.b = {1, 1e-12, 0};
  above.radius = 0.01;
  const std::vector<double> b = coincidence_biases({tube(below, 0.01), above});
  EXPECT_EQ(b[0], 0.0);
  EXPECT_GT(b[1], 0.0);
}

TEST(CoincidenceBiases, ThreeCoincidentSegmentsStepForward) {
  Segment s;
  s.a = {0, 0, 0};
  s.b = {1, 0, 0};
  s.radius = 0.01;
  const std::vector<double> b = coincidence_biases({s, s, s});
  EXPECT_EQ(b[0], 0.0);
  EXPECT_GT(b[1], 0.0);
  EXPECT_GT(b[2], b[1]);
}

TEST(CoincidenceBiases, TranslucentLiesBehindOpaqueEvenWhenLater) {
  const std::vector<double> b =
      coincidence_biases({tube(half_circle(16), 0.02), tube(half_circle(16), 0.02, 0.4f)});
  EXPECT_EQ(b[0], 0.0);
  EXPECT_LT(b[1], 0.0);
}

TEST(CoincidenceBiases, SeparateOrUnlikeCurvesGetNone) {
  std::vector<Eigen::Vector3d> shifted = half_circle(16);
  for (Eigen::Vector3d& p : shifted) p.z() += 0.01;  // half the radius off the first's line
  Segment across;  // crosses the half circle at (0, 1, 0), perpendicular to it
  across.a = {0, 0.5, 0};
  across.b = {0, 1.5, 0};
  across.radius = 0.02;
  const std::vector<double> b =
      coincidence_biases({tube(half_circle(16), 0.02), tube(shifted, 0.02), across,
                          tube(half_circle(16), 0.005)});  // 4x thinner
  for (const double x : b) EXPECT_EQ(x, 0.0);
}

TEST(CoincidenceBiases, RingsOnOneCircleOnly) {
  Ring a;
  Ring b = a;
  b.normal = -a.normal;  // the same circle
  Ring c = a;
  c.radius = 1.1;  // another circle
  const std::vector<double> biases = coincidence_biases({a, b, c});
  EXPECT_EQ(biases[0], 0.0);
  EXPECT_GT(biases[1], 0.0);
  EXPECT_EQ(biases[2], 0.0);
}

// 2,000 short separate segments and 20 trails of 20,000 points on the unit sphere (each on its
// own great circle, so their boxes all meet): the tests done stay a small multiple of the points
// (comparing every point with every segment of each pair of trails would be 190 x 2 x 3 x 20,000
// x 20,000 = 4.6e11), and nothing coincides.
TEST(CoincidenceBiases, LargeSceneIsNearLinear) {
  std::vector<Primitive> ps;
  for (int i = 0; i < 2000; ++i) {
    Segment s;
    s.a = {0.01 * (i % 50), 0.01 * (i / 50), 3.0};
    s.b = s.a + Eigen::Vector3d(0.004, 0.002 * ((i % 3) - 1), 0.001 * (i % 7));
    s.radius = 0.001;
    ps.push_back(s);
  }
  std::size_t points = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(std::cos(0.3 * k), std::sin(0.7 * k), 0.5 + 0.1 * k).normalized();
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    std::vector<Eigen::Vector3d> line;
    for (int i = 0; i < 20000; ++i) {
      const double a = 2 * kPi * i / 20000.0;
      line.push_back(std::cos(a) * u + std::sin(a) * v);
    }
    points += line.size();
    ps.push_back(tube(line, 0.01));
  }
  CoincidenceWork work;
  const std::vector<double> b = coincidence_biases(ps, nullptr, &work);
  EXPECT_FALSE(work.budget_exhausted);
  for (const double x : b) EXPECT_EQ(x, 0.0);
  const std::size_t items = ps.size() + points;
  EXPECT_LT(work.point_segment_tests, 4 * items);
  EXPECT_LT(work.cell_lookups, 8 * items);  // 3 a segment in each grid: here 2 grids
}

// 20,000 equal segments: every pair coincides, so the work is bounded by the budget instead.
TEST(CoincidenceBiases, HostileSceneStopsAtTheBudget) {
  Segment s;
  s.a = {0, 0, 0};
  s.b = {1, 0, 0};
  const std::vector<Primitive> ps(20000, s);
  CoincidenceWork work;
  const std::vector<double> b = coincidence_biases(ps, nullptr, &work);
  EXPECT_TRUE(work.budget_exhausted);
  const std::size_t items = ps.size() * 3;  // each segment and its two points
  EXPECT_EQ(work.point_segment_tests + work.cell_lookups + work.ring_tests,
            64 * items + (1u << 20));
  EXPECT_GT(b[1], 0.0);  // the first pairs were still ordered
}

// The `rotviz new` starter's world z axis (0.013, 1 long) inside the body z' arrow (shaft 0.0192):
// enclosed (radii 0.68 apart, not coincident: no bias), by the arrow alone, with its head.
TEST(EnclosingCurves, ThinAxisInsideAThickerArrow) {
  Segment world;
  world.a = {0, 0, 0};
  world.b = {0, 0, 1};
  world.radius = 0.013;
  Arrow body;
  body.origin = {0, 0, 0};
  body.vector = {0, 0, 0.8};
  body.radius = 0.0192;
  body.head_length = 0.1;
  body.head_radius = 0.04;
  Arrow translucent = body;
  translucent.color.a = 0.5f;
  const std::vector<Primitive> ps{world, body, translucent};
  const std::vector<std::vector<Enclosure>> e = enclosing_curves(ps);
  ASSERT_EQ(e.size(), 3u);
  ASSERT_EQ(e[0].size(), 1u);  // a translucent arrow encloses nothing: the axis shows through
  EXPECT_EQ(e[0][0].curve, 1u);
  EXPECT_EQ(e[0][0].radius, 0.0192);
  EXPECT_TRUE(e[0][0].line.back().isApprox(Eigen::Vector3d(0, 0, 0.7)));
  EXPECT_EQ(e[0][0].head_radius, 0.04);
  EXPECT_TRUE(e[0][0].head_apex.isApprox(Eigen::Vector3d(0, 0, 0.8)));
  EXPECT_TRUE(e[1].empty());  // the thicker is enclosed by none
  EXPECT_TRUE(e[2].empty());
  const std::vector<double> b = coincidence_biases(ps);  // the translucent copy's lies behind
  EXPECT_EQ(b[0], 0.0);
  EXPECT_EQ(b[1], 0.0);
  // Of similar radii they coincide instead, and neither encloses the other.
  world.radius = 0.017;
  EXPECT_TRUE(enclosing_curves({world, body})[0].empty());
}

}  // namespace
}  // namespace rotviz::scene
