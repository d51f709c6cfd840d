#pragma once
// The figure's text, drawn over the rendered frame through Dear ImGui's font atlas and draw
// lists: labels beside their 3D anchors (screen-aligned, faded behind spheres, never
// overlapping), the title at the top, the caption at the bottom and the readout panel at the top
// left. Every size is a fraction of the image height, so 3840×2160 has the layout of 1280×720.
#include "image/pixel_rect.hpp"
#include "render/figure_text.hpp"
#include "render/font_atlas.hpp"
#include "render/imgui_draw.hpp"
#include "render/label_layout.hpp"
#include "render/text_markup.hpp"
#include "scene/camera_view.hpp"
#include "scene/scene.hpp"

#include <Eigen/Core>

#include <vector>

struct ImGuiContext;
struct ImDrawList;

namespace rotviz {

class TextOverlay {
 public:
  TextOverlay();
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  /// Where `scene`'s text goes on `view`'s image, the labels at their anchors' projections, in
  /// the fonts of an image `type_height` pixels high (the image's height but for a layout made
  /// for another scale of type: the LaTeX overlay's): what draw() draws (empty for a scene
  /// without text).
  FigureText layout(const scene::Scene& scene, const scene::CameraView& view, int type_height);

  /// Draws `scene`'s text over the bound framebuffer (`view`'s image size, premultiplied), the
  /// labels at their anchors' projections. Does nothing for a scene without text.
  /// Returns the pixels it can have touched: the bounds of each panel's and each run's
  /// triangles, in GL's convention (none without text).
  std::vector<PixelRect> draw(const scene::Scene& scene, const scene::CameraView& view,
                              int type_height);

  /// Draws `text` centred in the bound framebuffer (`width` × `height`) in the caption font of
  /// a figure `type_height` pixels high: a contact sheet's band under a tile.
  void draw_band(const std::string& text, int width, int height, int type_height);

  /// The width in pixels the readout panel takes at the left of an image `height` pixels high
  /// (its type that of `type_height`), margins included (0 without a readout): the renderer
  /// centres the figure in the rest.
  double reserved_left(const scene::Scene& scene, int height, int type_height);
  /// The height in pixels the table takes at the bottom (0 without one), margins included.
  double reserved_bottom(const scene::Scene& scene, int height, int type_height);

 private:
  void prepare(const scene::Scene& scene, int height);
  Eigen::Vector2d panel_size(const scene::Readout& readout) const;
  /// The table's column widths and row height, and its size with padding.
  struct TableLayout {
    std::vector<double> columns;
    double row = 0, pad = 0;
    Eigen::Vector2d size = Eigen::Vector2d::Zero();
  };
  TableLayout table_layout(const scene::Table& table) const;

  FontAtlas fonts_;  // before the context, which refers to it
  /// The fonts at kLayoutHeight, where the labels' places are chosen (layout()).
  FontAtlas layout_fonts_;
  ImGuiContext* context_ = nullptr;
  ImguiDraw draw_;
};

}  // namespace rotviz
