// The CPU mesh builders: unit outward normals, counter-clockwise winding seen from outside,
// closed surfaces (every edge shared by exactly two triangles once coincident vertices are
// welded), sizes, and the tube's placement along its polyline.
#include "render/mesh.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace rotviz {
namespace {

Eigen::Vector3d position(const Vertex& v) {
  return {v.position[0], v.position[1], v.position[2]};
}
Eigen::Vector3d normal(const Vertex& v) {
  return {v.normal[0], v.normal[1], v.normal[2]};
}

struct Triangle {
  Eigen::Vector3d a, b, c;
  std::array<std::uint32_t, 3> index;
  Eigen::Vector3d cross() const { return (b - a).cross(c - a); }
  double area() const { return 0.5 * cross().norm(); }
  Eigen::Vector3d centroid() const { return (a + b + c) / 3.0; }
};

std::vector<Triangle> triangles(const Mesh& m) {
  std::vector<Triangle> out;
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const std::uint32_t ia = m.indices[i], ib = m.indices[i + 1], ic = m.indices[i + 2];
    out.push_back({position(m.vertices[ia]),
                   position(m.vertices[ib]),
                   position(m.vertices[ic]),
                   {ia, ib, ic}});
  }
  return out;
}

void expect_valid_indices(const Mesh& m) {
  ASSERT_FALSE(m.vertices.empty());
  ASSERT_FALSE(m.indices.empty());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (std::uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
}

void expect_unit_normals(const Mesh& m) {
  for (const Vertex& v : m.vertices) {
    ASSERT_TRUE(position(v).allFinite());
    EXPECT_NEAR(normal(v).norm(), 1.0, 1e-6);
  }
}

// The exact outward unit normals of the faces meeting at a point of the ideal shape: one inside
// a face, two on a rim where a side meets a cap, none where the normal is undefined (an apex).
using Faces = std::function<std::vector<Eigen::Vector3d>(const Eigen::Vector3d&)>;

// Each vertex normal is the exact outward normal of one of the faces at its position.
void expect_outward_normals(const Mesh& m, const Faces& faces) {
  for (const Vertex& v : m.vertices) {
    const std::vector<Eigen::Vector3d> candidates = faces(position(v));
    if (candidates.empty()) continue;
    double best = -1;
    for (const Eigen::Vector3d& c : candidates) best = std::max(best, normal(v).dot(c));
    EXPECT_GT(best, 1 - 1e-5) << "vertex (" << position(v).transpose() << ") normal ("
                              << normal(v).transpose() << ")";
  }
}

// Each non-degenerate triangle's geometric normal (b − a) × (c − a) agrees with its vertex
// normals, which expect_outward_normals checks against the exact outward normals: so the
// triangles wind counter-clockwise seen from outside.
void expect_counter_clockwise(const Mesh& m) {
  int degenerate = 0;
  for (const Triangle& t : triangles(m)) {
    if (t.area() < 1e-12) {
      ++degenerate;
      continue;
    }
    const Eigen::Vector3d g = t.cross().normalized();
    for (std::uint32_t i : t.index) {
      EXPECT_GT(g.dot(normal(m.vertices[i])), 0.0)
          << "triangle at (" << t.centroid().transpose() << ") winds against its normals";
    }
  }
  EXPECT_EQ(degenerate, 0) << "zero-area triangles";
}

// Welds vertices closer than `tolerance` (positions only: seams and caps repeat positions with
// other normals), then checks that every undirected edge belongs to exactly two triangles and
// is traversed once in each direction (a closed, consistently oriented surface).
void expect_closed(const Mesh& m, double tolerance = 1e-5) {
  std::vector<int> id(m.vertices.size(), -1);
  std::vector<Eigen::Vector3d> welded;
  std::map<std::tuple<long, long, long>, std::vector<int>> grid;
  auto cell = [&](const Eigen::Vector3d& p) {
    return std::make_tuple(std::lround(p.x() / tolerance / 4), std::lround(p.y() / tolerance / 4),
                           std::lround(p.z() / tolerance / 4));
  };
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d p = position(m.vertices[i]);
    const auto [cx, cy, cz] = cell(p);
    for (long dx = -1; dx <= 1 && id[i] < 0; ++dx) {
      for (long dy = -1; dy <= 1 && id[i] < 0; ++dy) {
        for (long dz = -1; dz <= 1 && id[i] < 0; ++dz) {
          const auto it = grid.find({cx + dx, cy + dy, cz + dz});
          if (it == grid.end()) continue;
          for (int w : it->second) {
            if ((welded[w] - p).norm() < tolerance) {
              id[i] = w;
              break;
            }
          }
        }
      }
    }
    if (id[i] < 0) {
      id[i] = static_cast<int>(welded.size());
      welded.push_back(p);
      grid[{cx, cy, cz}].push_back(id[i]);
    }
  }
  std::map<std::pair<int, int>, int> directed;
  int collapsed = 0;
  for (const Triangle& t : triangles(m)) {
    const int a = id[t.index[0]], b = id[t.index[1]], c = id[t.index[2]];
    if (a == b || b == c || c == a) {
      ++collapsed;
      continue;
    }
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  EXPECT_EQ(collapsed, 0) << "triangles with two coincident corners";
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || back != 1) {
      if (++bad <= 5) {
        ADD_FAILURE() << "edge (" << welded[edge.first].transpose() << ") → ("
                      << welded[edge.second].transpose() << ") used " << count
                      << " times forward and " << back << " times backward";
      }
    }
  }
  EXPECT_EQ(bad, 0) << "open or inconsistently oriented edges";
}

void bounding_box(const Mesh& m, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(1e300);
  hi = -lo;
  for (const Vertex& v : m.vertices) {
    lo = lo.cwiseMin(position(v));
    hi = hi.cwiseMax(position(v));
  }
}

double enclosed_volume(const Mesh& m) {  // divergence theorem: Σ a · (b × c) / 6
  double v = 0;
  for (const Triangle& t : triangles(m)) v += t.a.dot(t.b.cross(t.c)) / 6.0;
  return v;
}

// The faces of the unit shapes.
std::vector<Eigen::Vector3d> cylinder_faces(const Eigen::Vector3d& p) {
  std::vector<Eigen::Vector3d> out;
  const double rho = Eigen::Vector2d(p.x(), p.y()).norm();
  if (rho > 1 - 1e-6) out.push_back(Eigen::Vector3d(p.x(), p.y(), 0).normalized());
  if (p.z() > 1 - 1e-6) out.push_back(Eigen::Vector3d::UnitZ());
  if (p.z() < 1e-6) out.push_back(-Eigen::Vector3d::UnitZ());
  return out;
}
// The side of the cone r = 1 − z has the outward normal (cos φ, sin φ, 1)/√2.
std::vector<Eigen::Vector3d> cone_faces(const Eigen::Vector3d& p) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector2d radial(p.x(), p.y());
  if (radial.norm() < 1e-6 && p.z() > 1 - 1e-6) return out;  // the apex
  if (std::abs(radial.norm() - (1 - p.z())) < 1e-6) {
    const Eigen::Vector2d r = radial.normalized();
    out.push_back(Eigen::Vector3d(r.x(), r.y(), 1.0).normalized());
  }
  if (p.z() < 1e-6) out.push_back(-Eigen::Vector3d::UnitZ());
  return out;
}
std::vector<Eigen::Vector3d> sphere_faces(const Eigen::Vector3d& p) {
  return {p.normalized()};
}
std::vector<Eigen::Vector3d> torus_faces(const Eigen::Vector3d& p) {
  const Eigen::Vector3d radial = Eigen::Vector3d(p.x(), p.y(), 0).normalized();
  return {(p - radial).normalized()};  // from the centre circle to the point
}

class RoundMeshes : public ::testing::TestWithParam<int> {};

TEST_P(RoundMeshes, Cylinder) {
  const int n = GetParam();
  const Mesh m = make_cylinder(n);
  expect_valid_indices(m);
  expect_unit_normals(m);
  expect_outward_normals(m, cylinder_faces);
  expect_counter_clockwise(m);
  expect_closed(m);
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  EXPECT_NEAR(lo.z(), 0.0, 1e-7);
  EXPECT_NEAR(hi.z(), 1.0, 1e-7);
  EXPECT_NEAR(hi.x(), 1.0, 1e-7);  // a vertex at φ = 0
  for (const Vertex& v : m.vertices) {
    const double r = Eigen::Vector2d(v.position[0], v.position[1]).norm();
    EXPECT_LE(r, 1.0 + 1e-6);
    if (std::abs(normal(v).z()) < 1e-6) {
      EXPECT_NEAR(r, 1.0, 1e-6);  // side vertices on r = 1
    }
  }
  // The inscribed n-gon prism: area n/2 sin(2π/n), height 1.
  EXPECT_NEAR(enclosed_volume(m), 0.5 * n * std::sin(2 * M_PI / n), 1e-5);
}

TEST_P(RoundMeshes, Cone) {
  const int n = GetParam();
  const Mesh m = make_cone(n);
  expect_valid_indices(m);
  expect_unit_normals(m);
  expect_outward_normals(m, cone_faces);
  expect_counter_clockwise(m);
  expect_closed(m);
  Eigen::Vector3d lo, hi;
  bounding_box(m, lo, hi);
  EXPECT_NEAR(lo.z(), 0.0, 1e-7);
  EXPECT_NEAR(hi.z(), 1.0, 1e-7);
  // Side vertex normals are the slant normal (cos φ, sin φ, 1)/√2 of the cone r = 1 − z.
  for (const Vertex& v : m.vertices) {
    if (normal(v).z() > 0) {
      EXPECT_NEAR(normal(v).z(), std::sqrt(0.5), 1e-6);
    }
  }
  // Inscribed pyramid: base area n/2 sin(2π/n), height 1, volume a third of the prism.
  EXPECT_NEAR(enclosed_volume(m), 0.5 * n * std::sin(2 * M_PI / n) / 3.0, 1e-5);
}

TEST_P(RoundMeshes, Sphere) {
  const int n = GetParam();
  for (int rings : {2, 3, n / 2 + 1}) {
    SCOPED_TRACE("rings " + std::to_string(rings));
    const Mesh m = make_sphere(rings, n);
    expect_valid_indices(m);
    expect_unit_normals(m);
    expect_outward_normals(m, sphere_faces);
    expect_counter_clockwise(m);
    expect_closed(m);
    for (const Vertex& v : m.vertices) EXPECT_NEAR(position(v).norm(), 1.0, 1e-6);
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    EXPECT_NEAR(hi.z(), 1.0, 1e-7);  // both poles
    EXPECT_NEAR(lo.z(), -1.0, 1e-7);
    EXPECT_GT(enclosed_volume(m), 0.0);
    EXPECT_LT(enclosed_volume(m), 4.0 / 3.0 * M_PI);
  }
  // A fine sphere encloses nearly the ball's volume.
  EXPECT_NEAR(enclosed_volume(make_sphere(64, 128)), 4.0 / 3.0 * M_PI, 0.01);
}

TEST_P(RoundMeshes, Torus) {
  const int n = GetParam();
  for (double minor : {0.1, 0.5, 0.9}) {
    SCOPED_TRACE("minor " + std::to_string(minor));
    const Mesh m = make_torus(minor, n, n / 2 + 2);
    expect_valid_indices(m);
    expect_unit_normals(m);
    expect_outward_normals(m, torus_faces);
    expect_counter_clockwise(m);
    expect_closed(m);
    for (const Vertex& v : m.vertices) {  // on the tube about the unit centre circle
      const Eigen::Vector3d p = position(v);
      const double rho = Eigen::Vector2d(p.x(), p.y()).norm();
      EXPECT_NEAR(std::hypot(rho - 1.0, p.z()), minor, 1e-6);
    }
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    EXPECT_NEAR(hi.x(), 1.0 + minor, 1e-6);
    EXPECT_NEAR(hi.z(), minor, 0.3 * minor);
    EXPECT_GT(enclosed_volume(m), 0.0);
  }
  // Fine: the volume approaches 2π² R r².
  EXPECT_NEAR(enclosed_volume(make_torus(0.25, 256, 64)), 2 * M_PI * M_PI * 0.0625, 0.01);
}

// 48 and 16 are the renderer's counts; the others are not multiples of 4.
INSTANTIATE_TEST_SUITE_P(Segments, RoundMeshes, ::testing::Values(3, 5, 6, 16, 48));

// Distance from p to the circle of radius R about the z axis in the xy plane.
double distance_to_circle(const Eigen::Vector3d& p, double R) {
  return std::hypot(Eigen::Vector2d(p.x(), p.y()).norm() - R, p.z());
}

std::vector<Eigen::Vector3d> arc(int samples, double R, double turn) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < samples; ++i) {
    const double a = turn * i / (samples - 1);
    p.emplace_back(R * std::cos(a), R * std::sin(a), 0.0);
  }
  return p;
}

TEST(Tube, StraightTubeIsACylinder) {
  const Eigen::Vector3d a(1, 2, 3), b(1, 2, 5);
  for (int segments : {3, 6, 16}) {
    SCOPED_TRACE("segments " + std::to_string(segments));
    const Mesh m = make_tube({a, b}, 0.25, segments);
    expect_valid_indices(m);
    expect_unit_normals(m);
    // The unit cylinder's faces, scaled by 0.25 and 2 and moved to (1, 2, 3).
    const Faces faces = [](const Eigen::Vector3d& p) {
      return cylinder_faces(
          Eigen::Vector3d((p.x() - 1) / 0.25, (p.y() - 2) / 0.25, (p.z() - 3) / 2));
    };
    expect_outward_normals(m, faces);
    expect_counter_clockwise(m);
    expect_closed(m);
    Eigen::Vector3d lo, hi;
    bounding_box(m, lo, hi);
    EXPECT_NEAR(lo.z(), 3.0, 1e-6);
    EXPECT_NEAR(hi.z(), 5.0, 1e-6);
    EXPECT_LE((hi - lo).head<2>().maxCoeff(), 0.5 + 1e-6);
  }
}

TEST(Tube, FollowsItsPolylineAtTheRadius) {
  // A fine quarter circle of radius 2: every side vertex is `radius` from the curve.
  const double R = 2.0, radius = 0.1;
  const std::vector<Eigen::Vector3d> points = arc(200, R, M_PI / 2);
  const Mesh m = make_tube(points, radius, 16);
  expect_valid_indices(m);
  expect_unit_normals(m);
  int side = 0;
  for (const Vertex& v : m.vertices) {
    const double d = distance_to_circle(position(v), R);
    EXPECT_LE(d, radius * (1 + 1e-4));  // end-disc vertices lie inside
    // Side vertices: normal = direction from the curve (the normal is perpendicular to the
    // tangent there, so such a vertex is not on an end disc).
    const Eigen::Vector3d p = position(v);
    const Eigen::Vector3d tangent =
        Eigen::Vector3d(-p.y(), p.x(), 0).normalized();  // circle tangent at the nearest point
    if (std::abs(normal(v).dot(tangent)) < 0.5) {
      ++side;
      EXPECT_NEAR(d, radius, radius * 1e-4);
      const Eigen::Vector3d foot = R * Eigen::Vector3d(p.x(), p.y(), 0).normalized();
      EXPECT_GT(normal(v).dot((p - foot).normalized()), 0.999);
    }
  }
  EXPECT_GE(side, 200 * 16);
}

TEST(Tube, CurvedTubeIsClosedAndOutward) {
  // A helix-like curve with a sharp-ish bend; each ring is a circle about its polyline point.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 40; ++i) {
    const double s = i / 39.0;
    points.emplace_back(std::cos(4 * s), std::sin(4 * s), 0.8 * s);
  }
  for (int segments : {5, 16}) {
    SCOPED_TRACE("segments " + std::to_string(segments));
    const Mesh m = make_tube(points, 0.05, segments);
    expect_valid_indices(m);
    expect_unit_normals(m);
    expect_closed(m);
    EXPECT_GT(enclosed_volume(m), 0.0);  // outward orientation overall
  }
}

TEST(Tube, TrailCapsMatchTheLastRing) {
  // A trail as rotating-frame draws it: the tip of a body axis about a tilted axis.
  const Eigen::Vector3d u = Eigen::Vector3d(0.45, 0.3, 1.0).normalized();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 128; ++i) {
    points.push_back(Eigen::AngleAxisd(2.0 * i / 127, u) * Eigen::Vector3d::UnitX());
  }
  const Mesh m = make_tube(points, 0.014, 16);
  expect_valid_indices(m);
  expect_closed(m);
}

TEST(Tube, DegenerateInput) {
  const Eigen::Vector3d p(1, 2, 3);
  EXPECT_TRUE(make_tube({}, 0.1, 8).vertices.empty());
  EXPECT_TRUE(make_tube({}, 0.1, 8).indices.empty());
  EXPECT_TRUE(make_tube({p}, 0.1, 8).indices.empty());
  EXPECT_TRUE(make_tube({p, p, p}, 0.1, 8).indices.empty());  // one distinct point
  // Consecutive duplicates are skipped: the same tube as without them.
  const Eigen::Vector3d q(1, 2, 4), r(2, 2, 4);
  const Mesh clean = make_tube({p, q, r}, 0.1, 8);
  const Mesh dup = make_tube({p, p, q, q, q, r, r}, 0.1, 8);
  ASSERT_EQ(clean.vertices.size(), dup.vertices.size());
  ASSERT_EQ(clean.indices, dup.indices);
  for (std::size_t i = 0; i < clean.vertices.size(); ++i) {
    EXPECT_TRUE(position(clean.vertices[i]).isApprox(position(dup.vertices[i]), 1e-6));
  }
  expect_unit_normals(dup);
  expect_closed(dup);
  // A polyline that turns straight back still gives finite, unit normals.
  const Mesh back = make_tube({p, q, p}, 0.1, 8);
  for (const Vertex& v : back.vertices) {
    ASSERT_TRUE(position(v).allFinite());
    ASSERT_TRUE(normal(v).allFinite());
  }
}

}  // namespace
}  // namespace rotviz

namespace rotviz {
namespace {

double length_of(const std::vector<Eigen::Vector3d>& piece) {
  double l = 0;
  for (std::size_t i = 1; i < piece.size(); ++i) l += (piece[i] - piece[i - 1]).norm();
  return l;
}

TEST(SplitDashes, AlternatesDashesAndGapsAlongTheArc) {
  // A unit segment in 7 uneven steps: dashes of 0.1 with gaps of 0.1 give 5 dashes.
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0.05, 0, 0}, {0.33, 0, 0}, {0.34, 0, 0},
                                             {0.6, 0, 0}, {0.61, 0, 0}, {0.9, 0, 0}, {1, 0, 0}};
  const auto pieces = split_dashes(line, 0.1, 0.1);
  ASSERT_EQ(pieces.size(), 5u);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    EXPECT_NEAR(pieces[k].front().x(), 0.2 * static_cast<double>(k), 1e-12) << k;
    EXPECT_NEAR(length_of(pieces[k]), 0.1, 1e-12) << k;
  }
}

TEST(SplitDashes, DashesStayOnACurvedPolyline) {
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i <= 200; ++i) {
    const double a = 2 * M_PI * i / 200;
    circle.emplace_back(std::cos(a), std::sin(a), 0);
  }
  const auto pieces = split_dashes(circle, 0.08, 0.06);
  double drawn = 0;
  for (const auto& piece : pieces) {
    drawn += length_of(piece);
    for (const Eigen::Vector3d& q : piece) EXPECT_NEAR(q.norm(), 1.0, 1e-3);
  }
  const double total = length_of(circle);
  EXPECT_NEAR(drawn / total, 0.08 / 0.14, 0.02);  // the dash share of each period
}

}  // namespace
}  // namespace rotviz

namespace rotviz {
namespace {

TEST(SphereBand, VerticesLieOnTheSphereWithinTheBandAndFaceOutwards) {
  const Mesh m = make_sphere_band(0.4, 2.2, 12, 24);
  ASSERT_FALSE(m.indices.empty());
  for (const Vertex& v : m.vertices) {
    const Eigen::Vector3d p(v.position[0], v.position[1], v.position[2]);
    const Eigen::Vector3d n(v.normal[0], v.normal[1], v.normal[2]);
    EXPECT_NEAR(p.norm(), 1.0, 1e-6);
    EXPECT_GT(n.dot(p), 0.999);  // the outward normal of the sphere
    const double theta = std::acos(std::clamp(p.z(), -1.0, 1.0));
    EXPECT_GE(theta, 0.4 - 1e-5);
    EXPECT_LE(theta, 2.2 + 1e-5);
  }
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {  // counter-clockwise seen from outside
    const auto p = [&](std::size_t k) {
      const Vertex& v = m.vertices[m.indices[i + k]];
      return Eigen::Vector3d(v.position[0], v.position[1], v.position[2]);
    };
    const Eigen::Vector3d face = (p(1) - p(0)).cross(p(2) - p(0));
    if (face.norm() < 1e-12) continue;  // none expected away from the poles
    EXPECT_GT(face.dot(p(0) + p(1) + p(2)), 0.0) << i;
  }
}

}  // namespace
}  // namespace rotviz
