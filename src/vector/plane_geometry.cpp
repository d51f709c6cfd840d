#include "vector/plane_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rotviz {

Polyline2 convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 2) return p;  // the chains below need two points
  // (a − o) × (b − o): positive when o → a → b turns counter-clockwise (y up).
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Polyline2 h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // the lower hull, left to right
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {  // the upper hull, right to left
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k > 1 ? k - 1 : k);  // the last point is the first again
  return h;
}

Polyline2 inset_convex(const Polyline2& p, double d) {
  const std::size_t n = p.size();
  if (n < 3) return p;
  double area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    area += p[i].x() * p[(i + 1) % n].y() - p[(i + 1) % n].x() * p[i].y();
  }
  const double side = area > 0 ? 1 : -1;  // inward normal of edge e is side · (−e_y, e_x)
  Polyline2 out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e0 = (p[i] - p[(i + n - 1) % n]).normalized();
    const Eigen::Vector2d e1 = (p[(i + 1) % n] - p[i]).normalized();
    const Eigen::Vector2d n0 = side * Eigen::Vector2d(-e0.y(), e0.x());
    const Eigen::Vector2d n1 = side * Eigen::Vector2d(-e1.y(), e1.x());
    const double c = 1 + n0.dot(n1);  // 2 cos²(θ/2)
    if (!std::isfinite(c) || c < 0.1) return p;
    out[i] = p[i] + d * (n0 + n1) / c;
  }
  return out;
}

Polyline2 simplify(const Polyline2& p, double tolerance) {
  if (p.size() < 3) return p;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const Eigen::Vector2d d = p[b] - p[a];
    const double len = d.norm();
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Eigen::Vector2d q = p[i] - p[a];
      const double e = len < 1e-12 ? q.norm() : std::abs(d.x() * q.y() - d.y() * q.x()) / len;
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
  Polyline2 out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (keep[i]) out.push_back(p[i]);
  }
  return out;
}

}  // namespace rotviz
