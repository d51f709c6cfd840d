#pragma once
// Draws a Dear ImGui frame (the viewer's controls) over an image in memory, with the same GL
// context as the figure, so what the viewer shows is the figure's own pixels plus the UI.
#include "image/image.hpp"
#include "render/context.hpp"
#include "render/imgui_draw.hpp"

struct ImDrawData;

namespace rotviz {

class UiCanvas {
 public:
  /// Precondition: `context` is current and outlives the canvas.
  explicit UiCanvas(Context& context) : context_(context) {}

  /// Blends `data` over `image` (opaque RGBA8, row 0 at the top). The image is drawn first as
  /// a picture: OSMesa renders into its own buffer and copies it out, it never reads ours.
  void draw(const ImDrawData& data, Image& image);

 private:
  Context& context_;
  ImguiDraw draw_;
  GlTexture picture_ = make_texture();
};

}  // namespace rotviz
