#include "scene/coincidence.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>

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

// The budget of tests (coincidence.hpp): kBudgetPerItem per primitive and per centre-line
// point, plus kBudgetBase, far above what a scene of separate or coincident curves asks (each
// point tests the few segments near it).
constexpr std::size_t kBudgetPerItem = 64;
constexpr std::size_t kBudgetBase = std::size_t{1} << 20;
// The tests done so far against the budget.
class Budget {
 public:
  Budget(std::size_t limit, CoincidenceWork& work) : limit_(limit), work_(work) {}
  // Counts one test of a pair of rings; false once the budget is spent.
  bool ring_test() { return spend(work_.ring_tests); }
  bool point_segment_test() { return spend(work_.point_segment_tests); }
  bool cell_lookup() { return spend(work_.cell_lookups); }
  bool exhausted() const { return work_.budget_exhausted; }

 private:
  // Counts one test in `count` unless the budget is spent (then marks it so).
  bool spend(std::size_t& count) {
    if (used_ >= limit_) work_.budget_exhausted = true;
    if (work_.budget_exhausted) return false;
    ++used_;
    ++count;
    return true;
  }
  std::size_t limit_, used_ = 0;
  CoincidenceWork& work_;
};

// Whether point `p` with unit tangent `t` lies on the segment from `a` to `b` (within
// `tolerance`, the segment's direction parallel to t).
bool on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& t, const Eigen::Vector3d& a,
                const Eigen::Vector3d& b, double tolerance) {
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 < 1e-24) return false;
  const double u = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
  if ((a + u * d - p).squaredNorm() > tolerance * tolerance) return false;
  return t.cross(d / std::sqrt(len2)).norm() <= kParallel;
}

// Whether rings a and b coincide: one circle (centre, radius, unsigned normal), similar
// thicknesses.
bool rings_coincide(const Surface& a, const Surface& b) {
  const double near = kSameRadius * std::max(1.0, a.radius);
  return same(a.radius, b.radius) && (a.line[0] - b.line[0]).norm() <= near &&
         similar(a.thickness, b.thickness) && a.normal.cross(b.normal).norm() <= kSameRadius;
}

using Key = std::array<std::int64_t, 3>;
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 0;
    for (const std::int64_t v : k) {
      h = (h ^ static_cast<std::uint64_t>(v)) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

// The curves' segments in uniform grids, one for each cell side 2^e in use, each cell listing
// the (curve, segment) pairs a point in it can lie on. A curve of tolerance tol (kOnAxis r) and
// mean segment length m goes into the grid of the least 2^e >= 4 max(2 tol, m). Its segment k
// (from line[k - 1] to line[k]) is sampled at steps <= cell / 8, so a point p within tol of it
// (of its nearest point q) is within r = tol + cell / 16 <= 3/16 cell of a sample s
// (|s - q| <= cell / 16) on each axis: k is entered in every cell that the cube of half side
// 1.01 r about each sample meets (at most 2 a side, about 2.6 on average; 1% against
// rounding), and a point looks up its own cell in each grid only. Samples: at most
// 8 length / cell + 2 a segment, so (cell >= 4 m) at most 4 a segment on average, mostly in
// one cell; a cell holds about 4 to 8 segments of each curve through it.
class SegmentGrids {
 public:
  void add(std::uint32_t curve, const Surface& c) {
    double length = 0;
    std::size_t segments = 0;
    for (std::size_t k = 1; k < c.line.size(); ++k) {
      const double l = (c.line[k] - c.line[k - 1]).norm();
      if (l * l < 1e-24) continue;
      length += l;
      ++segments;
    }
    if (segments == 0) return;  // no segment any point can lie on
    const double tolerance = kOnAxis * c.radius;
    int e = 0;
    std::frexp(4 * std::max(2 * tolerance, length / static_cast<double>(segments)), &e);
    Grid& grid = grids_[e];
    grid.cell = std::ldexp(1.0, e);
    if (!(grid.cell > 0) || !std::isfinite(grid.cell)) grid.cell = 1;
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(1.01 * (tolerance + grid.cell / 16));
    for (std::size_t k = 1; k < c.line.size(); ++k) {
      const Eigen::Vector3d d = c.line[k] - c.line[k - 1];
      if (d.squaredNorm() < 1e-24) continue;
      const double steps = std::ceil(8 * d.norm() / grid.cell);
      const std::size_t n = steps < 1 ? 1 : static_cast<std::size_t>(steps);
      const Entry entry{curve, static_cast<std::uint32_t>(k)};
      for (std::size_t i = 0; i <= n; ++i) {
        const Eigen::Vector3d s =
            c.line[k - 1] + d * (static_cast<double>(i) / static_cast<double>(n));
        const Key lo = grid.key_of(s - reach), hi = grid.key_of(s + reach);
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
          for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
            for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
              // A segment's entries come one after another: one entry a cell.
              std::vector<Entry>& entries = grid.cells[{x, y, z}];
              if (entries.empty() || entries.back() != entry) entries.push_back(entry);
            }
          }
        }
      }
    }
  }

  // Calls f(curve, segment) for every segment listed in p's cell of each grid, until f returns
  // false or the budget is spent (a lookup counts: curves of many sizes make many grids).
  template <class F>
  void near(const Eigen::Vector3d& p, Budget& budget, F&& f) const {
    for (const auto& [e, grid] : grids_) {
      if (!budget.cell_lookup()) return;
      const auto found = grid.cells.find(grid.key_of(p));
      if (found == grid.cells.end()) continue;
      for (const Entry& entry : found->second) {
        if (!f(entry[0], entry[1])) return;
      }
    }
  }

 private:
  using Entry = std::array<std::uint32_t, 2>;  // curve, segment
  struct Grid {
    double cell = 1;
    std::unordered_map<Key, std::vector<Entry>, KeyHash> cells;
    // The cell index floor(x / cell) per axis, clamped to ±2^60 (monotone, so a point's cell
    // stays among those its segments were entered in); 0 for a non-finite x.
    Key key_of(const Eigen::Vector3d& p) const {
      Key key{};
      for (int a = 0; a < 3; ++a) {
        const double v = std::floor(p[a] / cell);
        key[a] = std::isfinite(v) ? static_cast<std::int64_t>(std::clamp(v, -0x1p60, 0x1p60)) : 0;
      }
      return key;
    }
  };
  std::map<int, Grid> grids_;  // by the exponent of the cell side
};

// For each primitive, the others it coincides with (ascending). Curves: a and b coincide when
// their radii are similar and a vertex or segment midpoint of one lies in the other's box and
// on its centre line (within the other's tolerance, tangents parallel), each point looking up
// only the segments of its cells. Rings: by a sweep over them sorted by radius (equal radii lie
// together).
// With `inside`, instead: for each curve, the opaque curves of more than 1 / 0.8 its radius
// that it shares a stretch of centre line with (the same test), ascending.
std::vector<std::vector<std::size_t>> coincident_pairs(const std::vector<Surface>& s,
                                                       Budget& budget, bool inside = false) {
  std::vector<std::vector<std::size_t>> with(s.size());
  SegmentGrids grids;
  std::vector<std::size_t> rings;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i].kind == Kind::curve) grids.add(static_cast<std::uint32_t>(i), s[i]);
    if (s[i].kind == Kind::ring) rings.push_back(i);
  }
  std::vector<std::size_t> found(s.size(), s.size());  // found[b] == a: b already with a
  for (std::size_t a = 0; a < s.size() && !budget.exhausted(); ++a) {
    if (s[a].kind != Kind::curve) continue;
    const std::vector<Eigen::Vector3d>& line = s[a].line;
    for (std::size_t i = 1; i < line.size() && !budget.exhausted(); ++i) {
      const Eigen::Vector3d d = line[i] - line[i - 1];
      if (d.squaredNorm() < 1e-24) continue;
      const Eigen::Vector3d t = d.normalized();
      for (const Eigen::Vector3d& p :
           {line[i - 1], Eigen::Vector3d(0.5 * (line[i - 1] + line[i])), line[i]}) {
        grids.near(p, budget, [&](std::size_t b, std::size_t k) {
          const bool wanted = inside ? s[b].opaque && !similar(s[a].radius, s[b].radius) &&
                                           s[a].radius < s[b].radius
                                     : similar(s[a].radius, s[b].radius);
          if (b == a || found[b] == a || !wanted || !s[b].box.contains(p)) return true;
          if (!budget.point_segment_test()) return false;
          if (on_segment(p, t, s[b].line[k - 1], s[b].line[k], kOnAxis * s[b].radius)) {
            found[b] = a;
            with[a].push_back(b);
            if (!inside) with[b].push_back(a);
          }
          return true;
        });
      }
    }
  }
  if (inside) return with;
  std::sort(rings.begin(), rings.end(), [&](std::size_t a, std::size_t b) {
    return s[a].radius < s[b].radius || (s[a].radius == s[b].radius && a < b);
  });
  for (std::size_t u = 0; u < rings.size() && !budget.exhausted(); ++u) {
    for (std::size_t v = u + 1; v < rings.size() && same(s[rings[u]].radius, s[rings[v]].radius);
         ++v) {
      if (!budget.ring_test()) break;
      // As the bias reads them: the opaque one first when one is translucent, else the earlier.
      std::size_t i = std::min(rings[u], rings[v]), j = std::max(rings[u], rings[v]);
      if (s[i].opaque != s[j].opaque && !s[i].opaque) std::swap(i, j);
      if (rings_coincide(s[i], s[j])) {
        with[i].push_back(j);
        with[j].push_back(i);
      }
    }
  }
  for (std::vector<std::size_t>& w : with) {
    std::sort(w.begin(), w.end());
    w.erase(std::unique(w.begin(), w.end()), w.end());
  }
  return with;
}

}  // namespace

std::vector<double> coincidence_biases(const std::vector<Primitive>& primitives,
                                       std::vector<bool>* beaten, CoincidenceWork* work) {
  std::vector<Surface> surfaces;
  surfaces.reserve(primitives.size());
  std::size_t items = primitives.size();
  for (const Primitive& p : primitives) {
    surfaces.push_back(surface_of(p));
    items += surfaces.back().line.size();
  }
  CoincidenceWork local;
  Budget budget(kBudgetPerItem * items + kBudgetBase, work ? *work : local);
  const std::vector<std::vector<std::size_t>> with = coincident_pairs(surfaces, budget);
  std::vector<double> biases(primitives.size(), 0.0);
  if (beaten) beaten->assign(primitives.size(), false);
  auto radius = [](const Surface& s) { return s.thickness > 0 ? s.thickness : s.radius; };
  // Opaque primitives first: each in front of the earlier opaque ones it coincides with.
  // Translucent ones then: in front of the earlier translucent ones, behind every opaque one.
  for (const bool opaque : {true, false}) {
    for (std::size_t j = 0; j < surfaces.size(); ++j) {
      if (surfaces[j].opaque != opaque) continue;
      const double rj = radius(surfaces[j]);
      double up = 0.0, down = std::numeric_limits<double>::infinity();
      for (const std::size_t i : with[j]) {
        const bool behind_it = !opaque && surfaces[i].opaque;
        if ((i > j && !behind_it) || (surfaces[i].opaque != opaque && !behind_it)) continue;
        const double ri = radius(surfaces[i]);
        const double step = kFacetDepth * std::max(ri, rj);
        if (behind_it) {
          down = std::min(down, biases[i] - std::max(rj - ri, 0.0) - step);
          if (beaten) (*beaten)[j] = true;
        } else {
          up = std::max(up, biases[i] + std::max(ri - rj, 0.0) + step);
          if (beaten) (*beaten)[i] = true;
        }
      }
      biases[j] = std::min(up, down);
    }
  }
  return biases;
}

std::vector<std::vector<Enclosure>> enclosing_curves(const std::vector<Primitive>& primitives,
                                                     CoincidenceWork* work) {
  std::vector<Surface> surfaces;
  surfaces.reserve(primitives.size());
  std::size_t items = primitives.size();
  for (const Primitive& p : primitives) {
    surfaces.push_back(surface_of(p));
    items += surfaces.back().line.size();
  }
  CoincidenceWork local;
  Budget budget(kBudgetPerItem * items + kBudgetBase, work ? *work : local);
  const std::vector<std::vector<std::size_t>> inside = coincident_pairs(surfaces, budget, true);
  std::vector<std::vector<Enclosure>> out(primitives.size());
  for (std::size_t a = 0; a < inside.size(); ++a) {
    for (const std::size_t b : inside[a]) {
      Enclosure e{b, surfaces[b].radius, surfaces[b].line};
      if (const auto* arrow = std::get_if<Arrow>(&primitives[b])) {
        // The head as the renderer draws it (surface_of's shaft ends at its base).
        const double length = arrow->vector.norm();
        const double head = std::min(arrow->head_length, length / 1.5);
        e.head_apex = arrow->origin + arrow->vector;
        e.head_radius = arrow->head_radius * head / arrow->head_length;
      }
      out[a].push_back(std::move(e));
    }
  }
  return out;
}

}  // namespace rotviz::scene
