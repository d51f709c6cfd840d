#include "scene/coincidence.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotviz::scene {
namespace {

// Centres and ring radii taken as equal: within 1e-6 relative.
constexpr double kSameRadius = 1e-6;
// Tube radii taken as one: the smaller at least 0.8 of the larger. A tube of n >= 6 facets lies
// between r cos(pi / n) and r from its axis (cos 30 deg = 0.866), so a tube 0.8 as thick can
// still show through the facets of the thicker one (the gimbal's axle, 0.017, inside its body
// arrow's shaft, 0.0197 = 0.82 x 0.024).
constexpr double kSameThickness = 0.8;
// The depth step between coincident primitives, in radii: above a 6-sided tube's facet depth
// error r (1 - cos(pi / 6)) = 0.134 r (render/mesh_cache.hpp's levels start at 6).
constexpr double kFacetDepth = 0.15;
constexpr double kOnAxis = 0.02;    // distance from the other's centre line, in radii
constexpr double kParallel = 0.02;  // |t_a × t_b| of the tangents, about the angle in rad

enum class Kind { none, curve, ring };

// What decides coincidence: a curve's centre line and radius, a ring's centre, normal, radius
// and thickness. Spheres and patches have none: equal spheres have equal meshes (the same
// depth, so the first drawn wins), and a patch is offset from its sphere by the scene's author.
struct Surface {
  Kind kind = Kind::none;
  std::vector<Eigen::Vector3d> line;  // curve: centre line; ring: {centre}
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double radius = 0, thickness = 0;
  Eigen::AlignedBox3d box;  // the centre line's, padded by the radius
  bool opaque = true;
};

Surface surface_of(const Primitive& p) {
  Surface s;
  auto curve = [&s](std::vector<Eigen::Vector3d> line, double radius) {
    s.kind = Kind::curve;
    s.line = std::move(line);
    s.radius = radius;
  };
  if (const auto* t = std::get_if<Tube>(&p)) {
    curve(t->points, t->radius);
  } else if (const auto* g = std::get_if<Segment>(&p)) {
    curve({g->a, g->b}, g->radius);
  } else if (const auto* a = std::get_if<Arrow>(&p)) {
    // The shaft as the renderer draws it: the head is min(head_length, length / 1.5) long.
    const double length = a->vector.norm();
    if (length < 1e-9) return s;
    const double head = std::min(a->head_length, length / 1.5);
    curve({a->origin, a->origin + a->vector * ((length - head) / length)}, a->radius);
  } else if (const auto* r = std::get_if<Ring>(&p)) {
    s.kind = Kind::ring;
    s.line = {r->center};
    s.normal = r->normal.normalized();
    s.radius = r->radius;
    s.thickness = r->thickness;
  }
  s.opaque = std::visit([](const auto& x) { return x.color.a >= 1.0f; }, p);
  for (const Eigen::Vector3d& q : s.line) s.box.extend(q);
  if (!s.box.isEmpty()) {
    s.box.min().array() -= s.radius + s.thickness;
    s.box.max().array() += s.radius + s.thickness;
  }
  return s;
}

bool same(double a, double b) {
  return std::abs(a - b) <= kSameRadius * std::max(a, b);
}
bool similar(double a, double b) {
  return std::min(a, b) >= kSameThickness * std::max(a, b);
}

// Whether point `p` with unit tangent `t` lies on the centre line `line` (within `tolerance`,
// on a segment whose direction is parallel to t).
bool on_line(const Eigen::Vector3d& p, const Eigen::Vector3d& t,
             const std::vector<Eigen::Vector3d>& line, double tolerance) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector3d d = line[i] - line[i - 1];
    const double len2 = d.squaredNorm();
    if (len2 < 1e-24) continue;
    const double u = std::clamp((p - line[i - 1]).dot(d) / len2, 0.0, 1.0);
    if ((line[i - 1] + u * d - p).squaredNorm() > tolerance * tolerance) continue;
    if (t.cross(d / std::sqrt(len2)).norm() <= kParallel) return true;
  }
  return false;
}

// Whether a vertex or segment midpoint of `a` lies on `b`'s centre line.
bool shares_stretch(const std::vector<Eigen::Vector3d>& a, const Surface& b) {
  const double tolerance = kOnAxis * b.radius;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const Eigen::Vector3d d = a[i] - a[i - 1];
    if (d.squaredNorm() < 1e-24) continue;
    const Eigen::Vector3d t = d.normalized();
    for (const Eigen::Vector3d& p : {a[i - 1], Eigen::Vector3d(0.5 * (a[i - 1] + a[i])), a[i]}) {
      if (b.box.contains(p) && on_line(p, t, b.line, tolerance)) return true;
    }
  }
  return false;
}

bool coincide(const Surface& a, const Surface& b) {
  if (a.kind == Kind::none || a.kind != b.kind) return false;
  if (!a.box.intersects(b.box)) return false;
  const double near = kSameRadius * std::max(1.0, a.radius);
  switch (a.kind) {
    case Kind::curve:
      return similar(a.radius, b.radius) &&
             (shares_stretch(a.line, b) || shares_stretch(b.line, a));
    case Kind::ring:
      return same(a.radius, b.radius) && (a.line[0] - b.line[0]).norm() <= near &&
             similar(a.thickness, b.thickness) && a.normal.cross(b.normal).norm() <= kSameRadius;
    case Kind::none:
      break;
  }
  return false;
}

}  // namespace

std::vector<double> coincidence_biases(const std::vector<Primitive>& primitives) {
  std::vector<Surface> surfaces;
  surfaces.reserve(primitives.size());
  for (const Primitive& p : primitives) surfaces.push_back(surface_of(p));
  std::vector<double> biases(primitives.size(), 0.0);
  auto radius = [](const Surface& s) { return s.thickness > 0 ? s.thickness : s.radius; };
  // Opaque primitives first: each in front of the earlier opaque ones it coincides with.
  // Translucent ones then: in front of the earlier translucent ones, behind every opaque one.
  for (const bool opaque : {true, false}) {
    for (std::size_t j = 0; j < surfaces.size(); ++j) {
      if (surfaces[j].opaque != opaque) continue;
      const double rj = radius(surfaces[j]);
      double up = 0.0, down = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < surfaces.size(); ++i) {
        const bool behind_it = !opaque && surfaces[i].opaque;
        if (i == j || (i > j && !behind_it) || (surfaces[i].opaque != opaque && !behind_it) ||
            !coincide(surfaces[i], surfaces[j])) {
          continue;
        }
        const double ri = radius(surfaces[i]);
        const double step = kFacetDepth * std::max(ri, rj);
        if (behind_it) {
          down = std::min(down, biases[i] - std::max(rj - ri, 0.0) - step);
        } else {
          up = std::max(up, biases[i] + std::max(ri - rj, 0.0) + step);
        }
      }
      biases[j] = std::min(up, down);
    }
  }
  return biases;
}

}  // namespace rotviz::scene
