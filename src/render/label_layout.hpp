#pragma once
// Where figure text goes, in pixels (x right, y down from the top-left corner), free of GL and
// fonts so it can be tested alone: labels beside their anchors without overlapping each other
// or the title, caption and readout, and kept inside the image.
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

/// A label to place: its anchor's projection, the screen direction to push it along (zero:
/// above right) and the size of its text.
struct LabelRequest {
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

/// Boxes for the labels, in order. Each is placed `gap` pixels beyond its anchor along `away`
/// (its nearest edge at that distance), then, if it overlaps a box placed before or a box of
/// `taken`, moved outwards in steps of half its height (up to 7) and turned in steps of 30°
/// (nearest first, all round) until it is free; a label that is free nowhere keeps its first
/// place. All are kept in `bounds`.
std::vector<Box> place_labels(const std::vector<LabelRequest>& labels, double gap,
                              const Box& bounds, const std::vector<Box>& taken);

/// Whether an occluder sphere (the hidden-line convention's, scene::Sphere::occluder) lies
/// between the viewer and `point`: crossed by the ray from `point` towards the eye
/// (perspective) or along the view direction (orthographic). A point on the sphere's surface
/// facing the viewer is not hidden.
bool hidden_from_viewer(const Eigen::Vector3d& point, const scene::Scene& scene);

}  // namespace rotviz
