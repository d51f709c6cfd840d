#include "render/label_layout.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace rotviz {

bool Box::overlaps(const Box& o) const {
  return min.x() < o.max().x() && o.min.x() < max().x() && min.y() < o.max().y() &&
         o.min.y() < max().y();
}

bool Box::inside(const Box& o) const {
  return min.x() >= o.min.x() && min.y() >= o.min.y() && max().x() <= o.max().x() &&
         max().y() <= o.max().y();
}

bool Capsule::overlaps(const Box& box) const {
  // Slab test of the segment a + τ (b − a), τ in [0, 1], against the grown box.
  const Eigen::Vector2d lo = box.min.array() - radius, hi = box.max().array() + radius;
  const Eigen::Vector2d d = b - a;
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double u = (lo[i] - a[i]) / d[i], v = (hi[i] - a[i]) / d[i];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

std::vector<Box> place_labels(const std::vector<LabelRequest>& labels, double gap,
                              const Box& bounds, const std::vector<Box>& taken,
                              const std::vector<Capsule>& figure) {
  std::vector<Box> placed;
  placed.reserve(labels.size());
  // A box beyond `anchor` along the unit direction `d`: its centre at the gap plus the box's
  // half-extent along d.
  auto box_along = [&](const LabelRequest& l, const Eigen::Vector2d& d, double distance) {
    const double extent = 0.5 * (std::abs(d.x()) * l.size.x() + std::abs(d.y()) * l.size.y());
    const Eigen::Vector2d center = l.anchor + d * (distance + extent);
    return Box{center - 0.5 * l.size, l.size};
  };
  auto clamp_into = [&](Box b) {
    const Eigen::Vector2d hi = (bounds.max() - b.size).cwiseMax(bounds.min);
    b.min = b.min.cwiseMax(bounds.min).cwiseMin(hi);
    return b;
  };
  constexpr int kSteps = 8, kStepsClearOfFigure = 5;
  std::vector<const Capsule*> near;  // the capsules within reach of the current label's search
  auto free = [&](const Box& b, bool of_figure) {
    for (const Box& o : placed) {
      if (b.overlaps(o)) return false;
    }
    for (const Box& o : taken) {
      if (b.overlaps(o)) return false;
    }
    if (of_figure) {
      for (const Capsule* c : near) {
        if (c->overlaps(b)) return false;
      }
    }
    return true;
  };
  for (const LabelRequest& l : labels) {
    const double n = l.away.norm();
    const Eigen::Vector2d d =
        n > 1e-3 ? Eigen::Vector2d(l.away / n) : Eigen::Vector2d(std::sqrt(0.5), -std::sqrt(0.5));
    const double reach = gap + 0.5 * l.size.y() * kStepsClearOfFigure + l.size.norm();
    const Box first = clamp_into(box_along(l, d, gap));
    // Every box the search tries: within `reach` of the anchor, or the first one, which clamping
    // into the bounds may have moved.
    const Eigen::Vector2d lo = (l.anchor.array() - reach).min(first.min.array());
    const Eigen::Vector2d hi = (l.anchor.array() + reach).max(first.max().array());
    const Box region{lo, hi - lo};
    near.clear();
    for (const Capsule& c : figure) {
      if (c.overlaps(region)) near.push_back(&c);
    }
    Box chosen = first;
    bool found = false;
    for (bool of_figure : {true, false}) {
      if (free(first, of_figure)) {
        found = true;
        break;
      }
      for (int step = 0; step < (of_figure ? kStepsClearOfFigure : kSteps) && !found; ++step) {
        for (double turn :
             {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 120.0, -120.0, 150.0, -150.0, 180.0}) {
          const double a = turn * M_PI / 180.0;
          const Eigen::Vector2d dt(std::cos(a) * d.x() - std::sin(a) * d.y(),
                                   std::sin(a) * d.x() + std::cos(a) * d.y());
          const Box b = box_along(l, dt, gap + 0.5 * l.size.y() * step);
          if (b.inside(bounds) && free(b, of_figure)) {
            chosen = b;
            found = true;
            break;
          }
        }
      }
      if (found) break;
    }
    placed.push_back(chosen);
  }
  return placed;
}

std::vector<Capsule> figure_capsules(const scene::Scene& scene, const scene::CameraView& view,
                                     double thin, double margin) {
  // A world length r at p covers |P(p + r right) − P(p)| pixels.
  const Eigen::Vector3d right = view.right();
  std::vector<Capsule> out;
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    Eigen::Vector2d pa, pb, ea, eb;
    if (!view.project(a, pa) || !view.project(b, pb) || !view.project(a + r * right, ea) ||
        !view.project(b + r * right, eb)) {
      return;
    }
    const double radius = std::max((ea - pa).norm(), (eb - pb).norm());  // the nearer end's
    if (radius >= thin) out.push_back({pa, pb, radius + margin});
  };
  auto opaque = [](const scene::Color& c) { return c.a >= 1.0f; };
  std::size_t segments = 0;
  for (const scene::Primitive& p : scene.primitives) {
    const auto* t = std::get_if<scene::Tube>(&p);
    if (t && opaque(t->color)) segments += t->points.size();
  }
  const std::size_t stride = segments / kMaxTubeCapsules + 1;
  for (const scene::Primitive& p : scene.primitives) {
    if (const auto* a = std::get_if<scene::Arrow>(&p)) {
      if (!opaque(a->color) || !(a->vector.norm() > 0)) continue;
      const double length = a->vector.norm();
      const double head = std::min(a->head_length, length);
      const Eigen::Vector3d neck = a->origin + a->vector * (1.0 - head / length);
      add(a->origin, neck, a->radius);
      add(neck, a->origin + a->vector, 0.6 * a->head_radius);
    } else if (const auto* g = std::get_if<scene::Segment>(&p)) {
      if (opaque(g->color)) add(g->a, g->b, g->radius);
    } else if (const auto* s = std::get_if<scene::Sphere>(&p)) {
      if (opaque(s->color)) add(s->center, s->center, s->radius);
    } else if (const auto* t = std::get_if<scene::Tube>(&p)) {
      if (!opaque(t->color)) continue;
      const std::size_t n = t->points.size();
      for (std::size_t i = 0; i + 1 < n; i += stride) {
        add(t->points[i], t->points[std::min(i + stride, n - 1)], t->radius);
      }
    } else if (const auto* r = std::get_if<scene::Ring>(&p)) {
      if (!opaque(r->color) || !(r->normal.norm() > 0)) continue;
      const Eigen::Vector3d n = r->normal.normalized();
      const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
      constexpr int kSamples = 48;
      for (int i = 0; i < kSamples; ++i) {
        const double a0 = 2 * M_PI * i / kSamples, a1 = 2 * M_PI * (i + 1) / kSamples;
        add(r->center + r->radius * (std::cos(a0) * u + std::sin(a0) * v),
            r->center + r->radius * (std::cos(a1) * u + std::sin(a1) * v), r->thickness);
      }
    }
    if (out.size() > kMaxFigureCapsules) return {};
  }
  return out;
}

bool hidden_from_viewer(const Eigen::Vector3d& point, const scene::Scene& scene,
                        const scene::CameraView& view) {
  for (const scene::Primitive& p : scene.primitives) {
    const auto* s = std::get_if<scene::Sphere>(&p);
    if (s && s->occluder && view.sphere_hides(s->center, s->radius, point)) return true;
  }
  return false;
}

}  // namespace rotviz
