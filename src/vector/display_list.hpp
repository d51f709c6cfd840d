#pragma once
// A figure's visual layer in 2D: strokes, fills and text in pixels of the figure (x right,
// y down from the top-left corner), in the order they are painted (back to front). Built once
// from the evaluated scene and the renderer's depth (build_display_list.hpp); every vector
// format (SVG, PDF, PDF + LaTeX) is written from it. Plain data: no GL, no files.
#include "render/figure_text.hpp"
#include "scene/color.hpp"

#include <Eigen/Core>

#include <optional>
#include <utility>
#include <variant>
#include <vector>

namespace rotviz {

using Polyline2 = std::vector<Eigen::Vector2d>;

/// A line of constant width along `points`, butt-capped, round-joined; dashed when `dash` > 0
/// (dashes of `dash` pixels, gaps of `gap`).
struct Stroke {
  Polyline2 points;
  double width = 1;
  scene::Color color;
  double dash = 0, gap = 0;
};

/// A radial gradient with a focal point (SVG's radialGradient with fx, fy; cairo's pattern
/// between the circle of radius 0 at `focus` and the circle (`center`, `radius`)): the colour at
/// a point P is that of offset t where P = focus + t (Q − focus) and Q is on the circle.
struct Gradient {
  Eigen::Vector2d focus, center;
  double radius = 1;
  std::vector<std::pair<double, scene::Color>> stops;  // offsets 0 to 1, increasing
};

/// A region: the union of `contours` (filled non-zero; all wound the same way), in a flat
/// colour or a gradient, outlined by `outline` (closed contours, or open edges when
/// `outline_closed` is false) in a darker shade. When `clip` has contours, the fill and its
/// outline are painted only inside their union (non-zero): the part of the region that the
/// depth shows (build_display_list.hpp).
struct Fill {
  std::vector<Polyline2> contours;
  scene::Color color;
  std::optional<Gradient> gradient;  // painted instead of `color` when set
  std::vector<Polyline2> outline;
  bool outline_closed = true;
  scene::Color outline_color;
  double outline_width = 1;
  std::vector<Polyline2> clip;
};

using Shape = std::variant<Stroke, Fill>;

/// Which element of the scene a shape came from (for tests and for readers of the SVG).
struct DisplayItem {
  Shape shape;
  int primitive = -1;   // index into Scene::primitives
  bool hidden = false;  // a hidden run of a show_hidden curve (dashed, faint)
};

struct DisplayList {
  int width = 0, height = 0;       // the page, in pixels
  std::vector<DisplayItem> items;  // back to front
  FigureText text;                 // over the items
};

}  // namespace rotviz
