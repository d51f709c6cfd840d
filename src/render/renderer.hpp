#pragma once
// Draws a scene::Scene into an Image: the one renderer behind `render`, the tests and the
// viewer, so the same state gives the same pixels everywhere.
#include "image/image.hpp"
#include "image/pixel_rect.hpp"
#include "render/context.hpp"
#include "render/figure_text.hpp"
#include "scene/camera_view.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotviz {

/// The largest image rotviz renders: per side (llvmpipe's limit) and in area, which bounds the
/// memory of the frame buffers at 36 bytes a pixel (4× MSAA colour and depth, the resolved copy).
constexpr int kMaxRenderSide = 16384;
constexpr long kMaxRenderPixels = 8192L * 8192L;

struct RenderOptions {
  int width = 1280;
  int height = 720;
  bool transparent = false;  // background alpha 0 instead of white
  int samples = 4;           // MSAA samples per pixel
  /// Keep the leading opaque primitives that equal the previous frame's in a StaticLayer and
  /// copy them instead of drawing them again (the same pixels; false draws everything).
  bool static_layer = true;
  /// With the static layer: restore and resolve only the pixels that the moving primitives cover
  /// in this frame or the previous one, keeping the rest of the previous frame's resolved figure
  /// (the same pixels; false restores and resolves the whole content rectangle each frame).
  bool dirty_region = true;
  /// The figure's type (fonts, and the text's panels and gaps) at this multiple of the sizes
  /// for `height`: the LaTeX overlay's layout, made for the figure's width in the document.
  double type_scale = 1.0;
};

/// The pixels of `view`'s image that can be touched by the scene's primitives, in GL's rows (0
/// at the bottom): the projection of each primitive's world-space bounding box, with a 2-pixel
/// margin for antialiasing. The whole image when any box reaches behind the eye. Conservative:
/// it never clips a primitive.
PixelRect content_rect(const scene::Scene& scene, const scene::CameraView& view);

/// The pixels that can be touched by `primitives`, as content_rect for the whole scene.
PixelRect screen_rect(const std::vector<const scene::Primitive*>& primitives,
                      const scene::CameraView& view);

/// Which primitives a depth image holds: the opaque ones (alpha 1, as the figure's opaque pass
/// writes them, `show_hidden` curves whole) or the occluder spheres alone.
enum class DepthLayer { opaque, occluders };

/// A depth buffer of the figure and the camera view that made it: window depth in [0, 1] (1
/// where nothing was drawn), row 0 at the top; a world point p lands at pixel view.project(p)
/// with depth (z_ndc + 1) / 2 (view.ndc(p)), whose distance is view.depth_distance.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth;
  scene::CameraView view;
  float at(int x, int y) const { return depth[static_cast<std::size_t>(y) * width + x]; }
};

/// The stages of Renderer::render, in order: the primitives drawn into the multisample target,
/// their samples resolved into the default framebuffer, the text drawn over it, and OSMesa's copy
/// of that framebuffer into the caller's Image (at the closing glFinish).
enum class RenderStage { draw, resolve, text, read_back };

class Renderer {
 public:
  /// Precondition: `context` is current and outlives the renderer.
  explicit Renderer(Context& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` into `out` (resized as needed). Throws RenderError for a size beyond the
  /// driver's limits.
  void render(const scene::Scene& scene, const RenderOptions& options, Image& out);

  /// For a measurement of each stage (bench/frame_stages): render() then finishes the GL work of
  /// each stage before calling `observer` with it, which costs a little (an empty observer, the
  /// default, adds nothing). The pixels are the same either way.
  void set_stage_observer(std::function<void(RenderStage)> observer);

  /// How many primitives the last render() copied from its static layer instead of drawing.
  std::size_t static_primitives() const;
  /// How many triangle indices the last render() (or render_depth()) drew (the static layer's
  /// copied primitives not counted, the text not included): a deterministic measure of a frame's
  /// work, for the tests that a long sequence does no more work per frame as it goes on.
  std::size_t indices_drawn() const;
  /// The screen rectangle of the moving primitives of the last render() when it drew with the
  /// dirty region (RenderOptions::dirty_region); empty when it did not.
  PixelRect moving_rect() const;

  /// The depth of `layer` of `scene` at options' size, drawn with the meshes render() uses (so
  /// equal to the figure's depth there), one sample a pixel. Throws RenderError as render().
  DepthImage render_depth(const scene::Scene& scene, const RenderOptions& options,
                          DepthLayer layer);

  /// The figure's text as placed over the image of `options` (see TextOverlay::layout).
  FigureText text_layout(const scene::Scene& scene, const RenderOptions& options);

  /// A band of text alone: `text` centred on the background of `options`, in the caption font
  /// of a figure `type_height` pixels high (a contact sheet's label under a tile).
  void render_band(const std::string& text, const RenderOptions& options, int type_height,
                   Image& out);

 private:
  struct Impl;  // the GL side: shaders, targets, meshes, the text overlay (renderer.cpp)
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotviz
