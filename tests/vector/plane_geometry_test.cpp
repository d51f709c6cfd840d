// Polygons and polylines on the page (vector/plane_geometry.hpp): the convex hull, the inset of
// a convex polygon, and Douglas–Peucker simplification, each at its edge cases and thresholds.
#include "vector/plane_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rotviz {
namespace {

using V = Eigen::Vector2d;

double cross(const V& o, const V& a, const V& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Every point of `points` on the inner side of every edge of the counter-clockwise (y up)
// polygon `hull`, and every turn of the hull strictly counter-clockwise.
void expect_convex_hull_of(const Polyline2& hull, const std::vector<V>& points) {
  const std::size_t n = hull.size();
  ASSERT_GE(n, 3u);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_GT(cross(hull[i], hull[(i + 1) % n], hull[(i + 2) % n]), 0) << "turn at " << i + 1;
    for (const V& p : points) EXPECT_GE(cross(hull[i], hull[(i + 1) % n], p), -1e-9);
  }
}

TEST(ConvexHull, SquareWithInnerEdgeAndRepeatedPoints) {
  const std::vector<V> points = {{0, 0}, {2, 0},     {2, 2}, {0, 2}, {1, 0}, {2, 1},
                                 {1, 1}, {0.5, 1.5}, {2, 2}, {0, 0}, {1, 2}, {0, 1}};
  const Polyline2 h = convex_hull(points);
  // The corners alone, counter-clockwise from the lowest x (then lowest y).
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], V(0, 0));
  EXPECT_EQ(h[1], V(2, 0));
  EXPECT_EQ(h[2], V(2, 2));
  EXPECT_EQ(h[3], V(0, 2));
}

// An arrow head's silhouette: its apex and 48 points of its base circle, seen obliquely, as
// build_display_list gives them.
TEST(ConvexHull, ContainsEveryPointOfAConesSilhouette) {
  std::vector<V> points = {{300, 40}};
  for (int i = 0; i < 48; ++i) {
    const double phi = 2 * M_PI * i / 48;
    points.emplace_back(280 + 30 * std::cos(phi), 120 + 9 * std::sin(phi));
  }
  const Polyline2 h = convex_hull(points);
  expect_convex_hull_of(h, points);
  EXPECT_NE(std::find(h.begin(), h.end(), V(300, 40)), h.end()) << "the apex is a vertex";
  EXPECT_LE(h.size(), points.size());
}

TEST(ConvexHull, RandomPointsAreInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<V> points;
    for (int i = 0; i < 200; ++i) points.emplace_back(u(rng), u(rng));
    SCOPED_TRACE(trial);
    expect_convex_hull_of(convex_hull(points), points);
  }
}

TEST(ConvexHull, DegenerateInputs) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({{3, 4}}), Polyline2({{3, 4}}));
  EXPECT_EQ(convex_hull({{3, 4}, {1, 2}}), Polyline2({{1, 2}, {3, 4}}));
  // Collinear points: the two ends.
  EXPECT_EQ(convex_hull({{2, 2}, {0, 0}, {3, 3}, {1, 1}}), Polyline2({{0, 0}, {3, 3}}));
  // One point repeated: that point once.
  EXPECT_EQ(convex_hull({{5, 5}, {5, 5}, {5, 5}}), Polyline2({{5, 5}}));
}

// --- inset_convex ------------------------------------------------------------------------------

TEST(InsetConvex, SquareMovesInByTheDistanceEitherWinding) {
  const Polyline2 ccw = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline2 cw(ccw.rbegin(), ccw.rend());
  for (const Polyline2& p : {ccw, cw}) {
    const Polyline2 in = inset_convex(p, 1);
    ASSERT_EQ(in.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      const V expected = p[i].cwiseMax(V(1, 1)).cwiseMin(V(9, 9));  // each corner, 1 inwards
      EXPECT_NEAR((in[i] - expected).norm(), 0, 1e-12) << i;
    }
  }
}

// Every edge of the inset polygon lies at distance d inside its edge of the original: for an
// equilateral triangle of inradius ρ, the inset one has inradius ρ − d about the same centre.
TEST(InsetConvex, EdgesMoveAlongTheirNormals) {
  const double rho = 10, d = 1.5;
  Polyline2 tri;
  for (int i = 0; i < 3; ++i) {
    const double phi = M_PI / 2 + 2 * M_PI * i / 3;
    tri.emplace_back(2 * rho * std::cos(phi), 2 * rho * std::sin(phi));  // circumradius 2ρ
  }
  const Polyline2 in = inset_convex(tri, d);
  ASSERT_EQ(in.size(), 3u);
  for (const V& q : in) EXPECT_NEAR(q.norm(), 2 * (rho - d), 1e-12);
  for (std::size_t i = 0; i < 3; ++i) {
    const V a = in[i], b = in[(i + 1) % 3];
    EXPECT_NEAR(std::abs(cross(a, b, V(0, 0))) / (b - a).norm(), rho - d, 1e-12);
  }
}

// 1 + n₀·n₁ = 1 − cos θ for an interior angle θ: below 0.1 (θ < acos 0.9 ≈ 25.84°) the polygon
// is returned as it is.
TEST(InsetConvex, SharpVertexKeepsThePolygon) {
  const double threshold = std::acos(0.9);
  for (double apex : {threshold - 1e-3, threshold + 1e-3}) {
    // An isosceles triangle with its apex angle at the origin, opening along +x.
    const Polyline2 tri = {{0, 0},
                           {100 * std::cos(apex / 2), -100 * std::sin(apex / 2)},
                           {100 * std::cos(apex / 2), 100 * std::sin(apex / 2)}};
    const Polyline2 in = inset_convex(tri, 0.5);
    if (apex < threshold) {
      EXPECT_EQ(in, tri) << "apex " << apex;
    } else {
      EXPECT_NE(in, tri) << "apex " << apex;
      EXPECT_GT(in[0].x(), 0.5 / std::sin(apex / 2) - 1e-9);  // the apex's miter, along +x
    }
  }
}

TEST(InsetConvex, FewerThanThreeVerticesAreKept) {
  EXPECT_TRUE(inset_convex({}, 1).empty());
  const Polyline2 two = {{0, 0}, {5, 0}};
  EXPECT_EQ(inset_convex(two, 1), two);
}

// --- simplify ----------------------------------------------------------------------------------

TEST(Simplify, StraightLineKeepsItsEnds) {
  Polyline2 line;
  for (int i = 0; i <= 50; ++i) line.emplace_back(2.0 * i, 1.0 * i);
  EXPECT_EQ(simplify(line, 0.1), Polyline2({line.front(), line.back()}));
}

// A point exactly `tolerance` from the chord is dropped; one just beyond it is kept.
TEST(Simplify, ToleranceIsStrict) {
  const Polyline2 p = {{0, 0}, {5, 0.25}, {10, 0}};
  EXPECT_EQ(simplify(p, 0.25), Polyline2({{0, 0}, {10, 0}}));
  EXPECT_EQ(simplify(p, 0.2499), p);
}

// Every dropped point lies within the tolerance of the kept polyline's chord over it.
TEST(Simplify, DroppedPointsStayWithinTheTolerance) {
  Polyline2 wave;
  for (int i = 0; i <= 400; ++i) wave.emplace_back(i * 0.5, 20 * std::sin(i * 0.05));
  const double tol = 0.1;
  const Polyline2 s = simplify(wave, tol);
  EXPECT_LT(s.size(), wave.size() / 2);
  EXPECT_EQ(s.front(), wave.front());
  EXPECT_EQ(s.back(), wave.back());
  std::size_t k = 0;  // the kept point at or before wave[i]
  for (const V& q : wave) {
    if (k + 1 < s.size() && q == s[k + 1]) ++k;
    if (k + 1 >= s.size()) break;
    const V a = s[k], b = s[k + 1];
    EXPECT_LE(std::abs(cross(a, b, q)) / (b - a).norm(), tol + 1e-12) << q.transpose();
  }
}

// A closed loop (first point = last): the chord has length 0, so distances are to the start,
// and the farthest point is kept.
TEST(Simplify, ClosedLoopKeepsItsFarthestPoint) {
  Polyline2 loop;
  for (int i = 0; i <= 8; ++i) loop.emplace_back(std::cos(M_PI * i / 4), std::sin(M_PI * i / 4));
  loop.back() = loop.front();
  const Polyline2 s = simplify(loop, 0.5);
  ASSERT_GE(s.size(), 3u);
  EXPECT_NE(std::find(s.begin(), s.end(), loop[4]), s.end()) << "(−1, 0), 2 from the start";
}

TEST(Simplify, FewerThanThreePointsAreKept) {
  EXPECT_TRUE(simplify({}, 1).empty());
  const Polyline2 two = {{0, 0}, {0, 0}};
  EXPECT_EQ(simplify(two, 1), two);
}

}  // namespace
}  // namespace rotviz
