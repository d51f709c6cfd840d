#include "render/mesh.hpp"

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>

namespace rotviz {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

void add_vertex(Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  m.vertices.push_back({{static_cast<float>(p.x()), static_cast<float>(p.y()),
                         static_cast<float>(p.z())},
                        {static_cast<float>(n.x()), static_cast<float>(n.y()),
                         static_cast<float>(n.z())}});
}

std::uint32_t next_index(const Mesh& m) { return static_cast<std::uint32_t>(m.vertices.size()); }

// A disc in the plane through `centre` with outward normal `n`, spanned by unit vectors a, b
// (a × b = n keeps the triangles counter-clockwise seen from the outside).
void add_disc(Mesh& m, const Eigen::Vector3d& centre, const Eigen::Vector3d& a,
              const Eigen::Vector3d& b, double radius, int segments) {
  const Eigen::Vector3d n = a.cross(b);
  const std::uint32_t c = next_index(m);
  add_vertex(m, centre, n);
  for (int i = 0; i <= segments; ++i) {
    const double phi = kTwoPi * i / segments;
    add_vertex(m, centre + radius * (std::cos(phi) * a + std::sin(phi) * b), n);
  }
  for (int i = 0; i < segments; ++i) {
    m.indices.insert(m.indices.end(), {c, c + 1 + i, c + 2 + i});
  }
}

// Quads between two rings of `ring` vertices each, starting at indices r0 and r1.
void add_band(Mesh& m, std::uint32_t r0, std::uint32_t r1, int ring) {
  for (int i = 0; i < ring - 1; ++i) {
    const std::uint32_t a = r0 + i, b = r0 + i + 1, c = r1 + i, d = r1 + i + 1;
    m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
  }
}

}  // namespace

Mesh make_cylinder(int segments) {
  assert(segments >= 3 && "a cylinder needs at least 3 segments");
  Mesh m;
  for (int z = 0; z <= 1; ++z) {
    for (int i = 0; i <= segments; ++i) {
      const double phi = kTwoPi * i / segments;
      const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0.0);
      add_vertex(m, n + Eigen::Vector3d(0, 0, z), n);
    }
  }
  add_band(m, 0, static_cast<std::uint32_t>(segments + 1), segments + 1);
  add_disc(m, {0, 0, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 1.0, segments);
  // x, −y: the rim runs through the side's angles −φ, so the disc shares the side's rim edges.
  add_disc(m, {0, 0, 0}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 1.0, segments);
  return m;
}

Mesh make_cone(int segments) {
  assert(segments >= 3 && "a cone needs at least 3 segments");
  Mesh m;
  // Side: for the cone r = 1 − z the outward normal is (cos φ, sin φ, 1)/√2. The apex is
  // split into one vertex per segment so each face keeps its own normal there.
  for (int i = 0; i <= segments; ++i) {
    const double phi = kTwoPi * i / segments;
    const Eigen::Vector3d n = Eigen::Vector3d(std::cos(phi), std::sin(phi), 1.0).normalized();
    add_vertex(m, {std::cos(phi), std::sin(phi), 0.0}, n);
  }
  for (int i = 0; i <= segments; ++i) {
    const double phi = kTwoPi * (i + 0.5) / segments;
    add_vertex(m, {0, 0, 1}, Eigen::Vector3d(std::cos(phi), std::sin(phi), 1.0).normalized());
  }
  const std::uint32_t apex = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t a = i, b = i + 1, c = apex + i;
    m.indices.insert(m.indices.end(), {a, b, c});
  }
  add_disc(m, {0, 0, 0}, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), 1.0, segments);
  return m;
}

Mesh make_sphere(int rings, int segments) {
  assert(rings >= 2 && segments >= 3 && "a sphere needs at least 2 rings and 3 segments");
  Mesh m;
  for (int r = 0; r <= rings; ++r) {
    const double theta = M_PI * r / rings;  // polar angle from +z
    for (int i = 0; i <= segments; ++i) {
      const double phi = kTwoPi * i / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      add_vertex(m, n, n);
    }
  }
  // Going down from the north pole, ring r+1 lies below ring r: (a, c, d) and (a, d, b) wind
  // counter-clockwise seen from outside.
  for (int r = 0; r < rings; ++r) {
    const std::uint32_t r0 = r * (segments + 1), r1 = (r + 1) * (segments + 1);
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = r0 + i, b = r0 + i + 1, c = r1 + i, d = r1 + i + 1;
      if (r != 0) m.indices.insert(m.indices.end(), {a, c, b});
      if (r != rings - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  }
  return m;
}

Mesh make_sphere_band(double theta0, double theta1, int rings, int segments) {
  assert(0 <= theta0 && theta0 < theta1 && theta1 <= M_PI && "band needs 0 <= θ0 < θ1 <= π");
  assert(rings >= 1 && segments >= 3 && "a band needs a ring and 3 segments");
  Mesh m;
  for (int r = 0; r <= rings; ++r) {
    const double theta = theta0 + (theta1 - theta0) * r / rings;
    for (int i = 0; i <= segments; ++i) {
      const double phi = kTwoPi * i / segments;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      add_vertex(m, n, n);
    }
  }
  for (int r = 0; r < rings; ++r) {  // as in make_sphere: ring r+1 lies below ring r
    const auto r0 = static_cast<std::uint32_t>(r * (segments + 1));
    const auto r1 = static_cast<std::uint32_t>((r + 1) * (segments + 1));
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = r0 + i, b = r0 + i + 1, c = r1 + i, d = r1 + i + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  }
  return m;
}

Mesh make_torus(double minor, int segments, int tube_segments) {
  assert(minor > 0.0 && minor < 1.0 && "torus tube radius must lie in (0, 1)");
  assert(segments >= 3 && tube_segments >= 3 && "a torus needs at least 3 segments each way");
  Mesh m;
  for (int i = 0; i <= segments; ++i) {
    const double phi = kTwoPi * i / segments;
    const Eigen::Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
    for (int j = 0; j <= tube_segments; ++j) {
      const double psi = kTwoPi * j / tube_segments;
      const Eigen::Vector3d n = std::cos(psi) * radial + std::sin(psi) * Eigen::Vector3d::UnitZ();
      add_vertex(m, radial + minor * n, n);
    }
  }
  for (int i = 0; i < segments; ++i) {
    // Ring i+1 first: the tube's circle runs +z → outward, so this order winds outward.
    add_band(m, static_cast<std::uint32_t>((i + 1) * (tube_segments + 1)),
             static_cast<std::uint32_t>(i * (tube_segments + 1)), tube_segments + 1);
  }
  return m;
}

Mesh make_tube(const std::vector<Eigen::Vector3d>& points, double radius, int segments) {
  assert(segments >= 3 && "a tube needs at least 3 segments");
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::Vector3d& q : points) {
    if (p.empty() || (q - p.back()).norm() > 1e-9 * (1.0 + q.norm())) p.push_back(q);
  }
  Mesh m;
  if (p.size() < 2) return m;
  const std::size_t n = p.size();

  // Tangents: central differences inside, one-sided at the ends.
  std::vector<Eigen::Vector3d> tangent(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& before = p[i == 0 ? 0 : i - 1];
    const Eigen::Vector3d& after = p[i + 1 == n ? n - 1 : i + 1];
    tangent[i] = (after - before).normalized();
  }
  // Initial normal: any unit vector orthogonal to the first tangent.
  const Eigen::Vector3d t0 = tangent[0];
  Eigen::Vector3d normal = t0.unitOrthogonal();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {  // parallel transport: rotate the normal by the rotation taking t_{i-1} to t_i
      normal = Eigen::Quaterniond::FromTwoVectors(tangent[i - 1], tangent[i]) * normal;
      normal = (normal - normal.dot(tangent[i]) * tangent[i]).normalized();
    }
    const Eigen::Vector3d binormal = tangent[i].cross(normal);
    for (int j = 0; j <= segments; ++j) {
      const double phi = kTwoPi * j / segments;
      const Eigen::Vector3d dir = std::cos(phi) * normal + std::sin(phi) * binormal;
      add_vertex(m, p[i] + radius * dir, dir);
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    add_band(m, static_cast<std::uint32_t>(i * (segments + 1)),
             static_cast<std::uint32_t>((i + 1) * (segments + 1)), segments + 1);
  }
  // End discs, facing backwards at the start and forwards at the end, spanned by the first and
  // the last ring's own (transported) frames so that their rims are the rings: watertight.
  const Eigen::Vector3d n0 = t0.unitOrthogonal();
  add_disc(m, p.front(), n0, -t0.cross(n0), radius, segments);
  const Eigen::Vector3d t1 = tangent.back();
  add_disc(m, p.back(), normal, t1.cross(normal), radius, segments);
  return m;
}

std::vector<std::vector<Eigen::Vector3d>> split_dashes(const std::vector<Eigen::Vector3d>& points,
                                                       double dash, double gap) {
  assert(dash > 0 && gap > 0 && "dash and gap lengths must be positive");
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  bool drawing = true;
  double left = dash;  // arc length left in the current dash or gap
  std::vector<Eigen::Vector3d> piece;
  if (!points.empty()) piece.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    Eigen::Vector3d a = points[i - 1];
    const Eigen::Vector3d b = points[i];
    double length = (b - a).norm();
    while (length > left) {  // the segment crosses a dash/gap boundary
      const Eigen::Vector3d cut = a + (b - a) * (left / length);
      if (drawing) {
        piece.push_back(cut);
        pieces.push_back(std::move(piece));
        piece.clear();
      } else {
        piece = {cut};
      }
      length -= left;
      a = cut;
      drawing = !drawing;
      left = drawing ? dash : gap;
    }
    left -= length;
    if (drawing) piece.push_back(b);
  }
  if (drawing && piece.size() >= 2) pieces.push_back(std::move(piece));
  return pieces;
}

}  // namespace rotviz
