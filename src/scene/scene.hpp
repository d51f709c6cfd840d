#pragma once
// A scene at one instant: camera, lights and drawable primitives with numbers filled in.
// Pure data, no GL; built by evaluate() from a SceneDescription and drawn by the Renderer.
#include "scene/camera.hpp"
#include "scene/color.hpp"

#include <Eigen/Core>

#include <string>
#include <variant>
#include <vector>

namespace rotviz::scene {

/// A shaft from `origin` along `vector` ending in a cone head (the head is part of the length).
struct Arrow {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d vector = Eigen::Vector3d::UnitX();
  double radius = 0.02;       // shaft radius
  double head_radius = 0.05;  // cone base radius
  double head_length = 0.15;  // cone length; scaled down for arrows shorter than 1.5 heads
  Color color;
};

/// A capped cylinder between two points.
struct Segment {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::UnitX();
  double radius = 0.01;
  Color color;
};

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.05;
  Color color;
  /// An occluder hides the back parts of `show_hidden` tubes, which are then drawn faint and
  /// dashed there (the hidden-line convention); it is usually translucent itself.
  bool occluder = false;
};

/// A tube of constant radius along a polyline.
struct Tube {
  std::vector<Eigen::Vector3d> points;
  double radius = 0.01;
  Color color;
  bool show_hidden = false;  // where an occluder hides it, draw it faint and dashed
};

/// A torus: a circle of `radius` about `center` in the plane normal to `normal`,
/// swept by a tube of radius `thickness`.
struct Ring {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 1.0;
  double thickness = 0.02;
  Color color;
};

/// A band of the sphere about `center`: the points at polar angle θ in [theta0, theta1] from
/// `pole` (a chart's domain, drawn as a coloured, usually translucent, surface).
struct Patch {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d pole = Eigen::Vector3d::UnitZ();
  double radius = 1.0;
  double theta0 = 0.0, theta1 = M_PI;
  Color color;
};

using Primitive = std::variant<Arrow, Segment, Sphere, Tube, Ring, Patch>;

/// A directional light, given in camera coordinates (x right, y up, z towards the viewer) so the
/// shading stays the same as the camera orbits.
struct Light {
  Eigen::Vector3d direction = Eigen::Vector3d(0, 0, 1);  // towards the light
  double intensity = 1.0;
};

/// Text tied to a world point, drawn screen-aligned over the figure: beyond the anchor along the
/// screen image of `away` (an arrow's direction, say), or above right of it when `away` is zero
/// or points at the viewer. `text` is label markup: `x_1`, `x_{ab}` subscripts, `^` likewise
/// for superscripts, `'` a prime (render/text_markup.hpp).
struct Label {
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  Eigen::Vector3d away = Eigen::Vector3d::Zero();
  std::string text;
  Color color;
};

/// The rotation readout: the current rotation in the lecture's five coordinate systems, a line
/// each, and the singularity warning when it applies (empty otherwise).
struct Readout {
  std::vector<std::string> lines;
  std::string warning;
};

/// A table of text under the figure (bottom centre, above the caption), e.g. the lecture's trade-offs between the
/// coordinate systems: a header row and rows of cells.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  double ambient = 0.3;
  std::vector<Primitive> primitives;
  std::vector<Label> labels;
  std::string title;    // top centre
  std::string caption;  // bottom centre
  Readout readout;      // top left, when it has lines
  Table table;          // top right, when it has a header
};

}  // namespace rotviz::scene
