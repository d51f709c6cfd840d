#include "render/label_layout.hpp"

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

std::vector<Box> place_labels(const std::vector<LabelRequest>& labels, double gap,
                              const Box& bounds, const std::vector<Box>& taken) {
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
  auto free = [&](const Box& b) {
    for (const Box& o : placed) {
      if (b.overlaps(o)) return false;
    }
    for (const Box& o : taken) {
      if (b.overlaps(o)) return false;
    }
    return true;
  };
  for (const LabelRequest& l : labels) {
    const double n = l.away.norm();
    const Eigen::Vector2d d = n > 1e-3 ? Eigen::Vector2d(l.away / n)
                                       : Eigen::Vector2d(std::sqrt(0.5), -std::sqrt(0.5));
    const Box first = clamp_into(box_along(l, d, gap));
    Box chosen = first;
    bool found = free(first);
    for (int step = 0; step < 8 && !found; ++step) {
      for (double turn : {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 120.0, -120.0, 150.0,
                          -150.0, 180.0}) {
        const double a = turn * M_PI / 180.0;
        const Eigen::Vector2d dt(std::cos(a) * d.x() - std::sin(a) * d.y(),
                                 std::sin(a) * d.x() + std::cos(a) * d.y());
        const Box b = box_along(l, dt, gap + 0.5 * l.size.y() * step);
        if (b.inside(bounds) && free(b)) {
          chosen = b;
          found = true;
          break;
        }
      }
    }
    placed.push_back(chosen);
  }
  return placed;
}

bool hidden_from_viewer(const Eigen::Vector3d& point, const scene::Scene& scene) {
  const Eigen::Matrix4d view = scene.camera.view();
  const bool perspective = scene.camera.projection == scene::Projection::perspective;
  const Eigen::Vector3d eye = scene.camera.eye();
  // Towards the viewer: to the eye, or the camera's back axis (the view matrix's third row).
  const Eigen::Vector3d d = perspective ? Eigen::Vector3d((eye - point).normalized())
                                        : Eigen::Vector3d(view.block<1, 3>(2, 0).transpose());
  const double reach = perspective ? (eye - point).norm() : 1e300;
  for (const scene::Primitive& p : scene.primitives) {
    const auto* s = std::get_if<scene::Sphere>(&p);
    if (!s || !s->occluder) continue;
    // |point + τ d − c|² = r²: τ² + 2 b τ + c0 = 0 with b = d·(point − c), c0 = |point − c|² − r².
    const Eigen::Vector3d m = point - s->center;
    const double b = d.dot(m);
    const double c0 = m.squaredNorm() - s->radius * s->radius;
    const double disc = b * b - c0;
    if (disc <= 0) continue;
    const double far = -b + std::sqrt(disc);
    // Hidden when the far crossing lies ahead by more than a hair (1e-6 of the radius), so a
    // point on the surface facing the viewer is not hidden by its own sphere.
    if (far > 1e-6 * s->radius && -b - std::sqrt(disc) < reach) return true;
  }
  return false;
}

}  // namespace rotviz
