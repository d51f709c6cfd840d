#pragma once
// Draws a Dear ImGui frame (the viewer's controls) over an image in memory, with the same GL
// context as the figure, so what the viewer shows is the figure's own pixels plus the UI.
#include "image/image.hpp"
#include "render/context.hpp"

#include <memory>

struct ImDrawData;

namespace rotviz {

class UiCanvas {
 public:
  /// Precondition: `context` is current and outlives the canvas.
  explicit UiCanvas(Context& context);
  ~UiCanvas();
  UiCanvas(const UiCanvas&) = delete;
  UiCanvas& operator=(const UiCanvas&) = delete;

  /// Blends `data` over `image` (opaque RGBA8, row 0 at the top). The image is drawn first as
  /// a picture: OSMesa renders into its own buffer and copies it out, it never reads ours.
  void draw(const ImDrawData& data, Image& image);

 private:
  Context& context_;
  struct Gpu;  // the draw lists' renderer and the picture's texture (ui_canvas.cpp)
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace rotviz
