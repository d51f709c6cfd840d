#pragma once
// Where figure text goes, in pixels (x right, y down from the top-left corner), free of GL and
// fonts so it can be tested alone: labels beside their anchors without overlapping each other
// or the title, caption and readout, and kept inside the image.
#include "scene/camera_view.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <vector>

namespace rotviz {

struct Box {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // top-left corner
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  Eigen::Vector2d max() const { return min + size; }
  bool overlaps(const Box& o) const;
  bool inside(const Box& o) const;  // entirely within o
};

/// A piece of the drawn figure on screen, for labels to keep clear of: the segment a–b with
/// `radius` pixels around it (a disc when a = b).
struct Capsule {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double radius = 0.0;
  /// Whether the segment meets the box grown by `radius` on every side (a square-cornered
  /// Minkowski sum: conservative by at most 0.41 radius at the box's corners).
  bool overlaps(const Box& box) const;
};

/// A label to place: its anchor's projection, the screen direction to push it along (zero:
/// above right) and the size of its text.
struct LabelRequest {
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

/// Boxes for the labels, in order. Each is placed `gap` pixels beyond its anchor along `away`
/// (its nearest edge at that distance), then, if it overlaps a box placed before, a box of
/// `taken` or a capsule of `figure`, moved outwards in steps of half its height (up to 4) and
/// turned in steps of 30° (nearest first, all round) until it is free. Where no place that near
/// is clear of the figure, the search runs again clear of the other text only, out to 7 steps;
/// a label that is free nowhere keeps its first place. All are kept in `bounds`.
std::vector<Box> place_labels(const std::vector<LabelRequest>& labels, double gap,
                              const Box& bounds, const std::vector<Box>& taken,
                              const std::vector<Capsule>& figure = {});

/// The opaque primitives of `scene` as capsules on `view`'s image: arrows (shaft and head),
/// segments, spheres, tubes and rings sampled every 7.5°, each widened by `margin` pixels. Left
/// out, as labels may sit over them: translucent primitives (alpha < 1: an occluder sphere, a
/// chart's patch), lines thinner than `thin` pixels in radius (guides and axes, which the labels'
/// halo covers), and anything behind the eye. Opaque tubes of more than kMaxTubeCapsules segments
/// in all are followed by chords over every k-th point; a figure of more than kMaxFigureCapsules
/// capsules in all gives none (its labels are then placed clear of the text only), so that placing
/// kMaxLabels labels stays bounded work.
inline constexpr std::size_t kMaxTubeCapsules = 20000;
inline constexpr std::size_t kMaxFigureCapsules = 40000;
std::vector<Capsule> figure_capsules(const scene::Scene& scene, const scene::CameraView& view,
                                     double thin, double margin);

/// Whether an occluder sphere of `scene` (the hidden-line convention's, scene::Sphere::occluder)
/// lies between the viewer of `view` and `point` (scene::CameraView::sphere_hides). A point on
/// the sphere's surface facing the viewer is not hidden.
bool hidden_from_viewer(const Eigen::Vector3d& point, const scene::Scene& scene,
                        const scene::CameraView& view);

}  // namespace rotviz
