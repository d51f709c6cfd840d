#pragma once
// Draws a scene::Scene into an Image: the one renderer behind `render`, the tests and the
// viewer, so the same state gives the same pixels everywhere.
#include "render/context.hpp"
#include "render/gpu_mesh.hpp"
#include "render/image.hpp"
#include "render/mesh_cache.hpp"
#include "render/multisample_target.hpp"
#include "render/pixel_rect.hpp"
#include "render/shader.hpp"
#include "render/static_layer.hpp"
#include "render/text_overlay.hpp"
#include "scene/scene.hpp"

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
};

/// The pixels that can be touched by the scene's primitives: the projection of each
/// primitive's world-space bounding box, with a 2-pixel margin for antialiasing. The whole
/// image when any box reaches behind the eye. Conservative: it never clips a primitive.
PixelRect content_rect(const scene::Scene& scene, const Eigen::Matrix4d& view_projection, int width,
                       int height);

class Renderer {
 public:
  /// Precondition: `context` is current and outlives the renderer.
  explicit Renderer(Context& context);

  /// Renders `scene` into `out` (resized as needed). Throws RenderError for a size beyond the
  /// driver's limits.
  void render(const scene::Scene& scene, const RenderOptions& options, Image& out);

  /// How many primitives the last render() copied from its static layer instead of drawing.
  std::size_t static_primitives() const { return static_primitives_; }

  /// A band of text alone: `text` centred on the background of `options`, in the caption font
  /// of a figure `type_height` pixels high (a contact sheet's label under a tile).
  void render_band(const std::string& text, const RenderOptions& options, int type_height,
                   Image& out);

 private:
  void draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4d& model, const scene::Color& color,
                 GLsizei first = 0, GLsizei count = -1);
  void draw(const scene::Arrow& arrow);
  void draw(const scene::Segment& segment);
  void draw(const scene::Sphere& sphere);
  void draw(const scene::Ring& ring);
  void draw(const scene::Patch& patch);
  /// Premultiplied → straight alpha in place, as PNG expects.
  static void unpremultiply(Image& image);

  Context& context_;
  Shader shader_;
  MultisampleTarget target_;
  /// The radius in pixels of a ball of `radius` at `center`, as drawn in the current frame.
  double pixel_radius(const Eigen::Vector3d& center, double radius) const;

  MeshCache meshes_;
  TextOverlay text_;
  GpuMesh tubes_;             // every tube of the frame, streamed in one buffer
  StaticLayer static_layer_;  // the parts that have not changed since the previous frame
  std::size_t static_primitives_ = 0;
  Eigen::Matrix4d view_ = Eigen::Matrix4d::Identity();  // of the frame being drawn
  Eigen::Matrix4d projection_ = Eigen::Matrix4d::Identity();
  int height_ = 1;
};

}  // namespace rotviz
