#include "render/renderer.hpp"

#include "render/gpu_mesh.hpp"
#include "render/mesh_cache.hpp"
#include "render/multisample_target.hpp"
#include "render/render_error.hpp"
#include "render/shader.hpp"
#include "render/static_layer.hpp"
#include "render/text_overlay.hpp"
#include "scene/coincidence.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotviz {
namespace {

// The image height whose fonts the figure's text takes (RenderOptions::type_scale).
int type_height(const RenderOptions& options) {
  return std::max(1, static_cast<int>(std::lround(options.height * options.type_scale)));
}

// Model matrix placing the unit z-axis along `dir` from `origin`: columns are an orthonormal
// basis (x, y, dir/|dir|) scaled by (sx, sy, sz).
Eigen::Matrix4d along(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double sx,
                      double sy, double sz) {
  const Eigen::Vector3d z = dir.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x * sx;
  m.block<3, 1>(0, 1) = y * sy;
  m.block<3, 1>(0, 2) = z * sz;
  m.block<3, 1>(0, 3) = origin;
  return m;
}

Eigen::Vector3d center_of(const scene::Primitive& p) {
  struct {
    Eigen::Vector3d operator()(const scene::Arrow& a) const { return a.origin + 0.5 * a.vector; }
    Eigen::Vector3d operator()(const scene::Segment& s) const { return 0.5 * (s.a + s.b); }
    Eigen::Vector3d operator()(const scene::Sphere& s) const { return s.center; }
    Eigen::Vector3d operator()(const scene::Tube& t) const {
      return t.points.empty() ? Eigen::Vector3d::Zero() : t.points[t.points.size() / 2];
    }
    Eigen::Vector3d operator()(const scene::Ring& r) const { return r.center; }
    Eigen::Vector3d operator()(const scene::Patch& p) const { return p.center; }
  } visitor;
  return std::visit(visitor, p);
}

// An axis-aligned box in world space that contains the primitive.
Eigen::AlignedBox3d bounds_of(const scene::Primitive& p) {
  struct {
    Eigen::AlignedBox3d operator()(const scene::Arrow& a) const {
      Eigen::AlignedBox3d b(a.origin);
      b.extend(Eigen::Vector3d(a.origin + a.vector));
      return pad(b, std::max(a.radius, a.head_radius));
    }
    Eigen::AlignedBox3d operator()(const scene::Segment& s) const {
      Eigen::AlignedBox3d b(s.a);
      b.extend(s.b);
      return pad(b, s.radius);
    }
    Eigen::AlignedBox3d operator()(const scene::Sphere& s) const {
      return pad(Eigen::AlignedBox3d(s.center), s.radius);
    }
    Eigen::AlignedBox3d operator()(const scene::Tube& t) const {
      Eigen::AlignedBox3d b;
      for (const Eigen::Vector3d& q : t.points) b.extend(q);
      return pad(b, t.radius);
    }
    Eigen::AlignedBox3d operator()(const scene::Ring& r) const {
      return pad(Eigen::AlignedBox3d(r.center), r.radius + r.thickness);
    }
    Eigen::AlignedBox3d operator()(const scene::Patch& p) const {
      return pad(Eigen::AlignedBox3d(p.center), p.radius);
    }
    static Eigen::AlignedBox3d pad(Eigen::AlignedBox3d b, double r) {
      b.min().array() -= r;
      b.max().array() += r;
      return b;
    }
  } visitor;
  return std::visit(visitor, p);
}

const scene::Color& color_of(const scene::Primitive& p) {
  return std::visit([](const auto& x) -> const scene::Color& { return x.color; }, p);
}

}  // namespace

PixelRect content_rect(const scene::Scene& scene, const scene::CameraView& view) {
  std::vector<const scene::Primitive*> all;
  all.reserve(scene.primitives.size());
  for (const scene::Primitive& p : scene.primitives) all.push_back(&p);
  return screen_rect(all, view);
}

PixelRect screen_rect(const std::vector<const scene::Primitive*>& primitives,
                      const scene::CameraView& view) {
  const int width = view.width(), height = view.height();
  const PixelRect full{0, 0, width, height};
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  for (const scene::Primitive* p : primitives) {
    const Eigen::AlignedBox3d box = bounds_of(*p);
    if (box.isEmpty()) continue;
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3d ndc;
      // Behind the eye (or not a number): no finite bound, so draw everything.
      if (!view.ndc(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)), ndc)) {
        return full;
      }
      const double x = (ndc.x() * 0.5 + 0.5) * width;
      const double y = (ndc.y() * 0.5 + 0.5) * height;  // GL's rows: 0 at the bottom
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  // Two pixels of margin cover the antialiased edge; clamp to the image.
  const int left = std::clamp(static_cast<int>(std::floor(x0)) - 2, 0, width);
  const int bottom = std::clamp(static_cast<int>(std::floor(y0)) - 2, 0, height);
  const int right = std::clamp(static_cast<int>(std::ceil(x1)) + 2, 0, width);
  const int top = std::clamp(static_cast<int>(std::ceil(y1)) + 2, 0, height);
  if (right <= left || top <= bottom) return {0, 0, 0, 0};
  return {left, bottom, right - left, top - bottom};
}

struct Renderer::Impl {
  explicit Impl(Context& context);
  void render(const scene::Scene& scene, const RenderOptions& options, Image& out);
  DepthImage render_depth(const scene::Scene& scene, const RenderOptions& options,
                          DepthLayer layer);
  FigureText text_layout(const scene::Scene& scene, const RenderOptions& options);
  void render_band(const std::string& text, const RenderOptions& options, int type_height,
                   Image& out);

  struct TubeRanges {
    std::pair<GLsizei, GLsizei> solid;  // first index, count
    std::vector<std::pair<GLsizei, GLsizei>> dashes;
  };
  void check_size(const RenderOptions& options) const;
  /// Sets the frame's camera view (lens-shifted beside the readout and table) and the shader's
  /// uniforms; returns the view.
  const scene::CameraView& begin_frame(const scene::Scene& scene, const RenderOptions& options);
  /// Every tube of the frame (and the dashes of show_hidden ones) into tubes_, one range each.
  std::vector<TubeRanges> stream_tubes(const scene::Scene& scene);
  void draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4d& model, const scene::Color& color,
                 GLsizei first = 0, GLsizei count = -1);
  /// The depth bias of the next draws (shaders/mesh.vert's u_depth_bias: camera-space distance
  /// towards the eye, scene::coincidence_biases).
  void set_depth_bias(double bias);
  void draw(const scene::Arrow& arrow);
  void draw(const scene::Segment& segment);
  void draw(const scene::Sphere& sphere);
  void draw(const scene::Ring& ring);
  void draw(const scene::Patch& patch);
  /// With a stage observer: completes `stage`'s GL work and reports it. The multisample target
  /// is bound during the glFinish so that OSMesa does not copy the default framebuffer into the
  /// Image yet (it does so at a finish with the default framebuffer bound: the read-back stage).
  void end_stage(RenderStage stage);
  /// Premultiplied → straight alpha in place, as PNG expects.
  static void unpremultiply(Image& image);

  Context& context_;
  Shader shader_;
  MultisampleTarget target_;
  MultisampleTarget depth_target_;  // render_depth's, single-sampled
  /// The radius in pixels of a ball of `radius` at `center`, as drawn in the current frame.
  double pixel_radius(const Eigen::Vector3d& center, double radius) const {
    return camera_.pixel_radius(center, radius);
  }

  MeshCache meshes_;
  TextOverlay text_;
  GpuMesh tubes_;             // every tube of the frame, streamed in one buffer
  StaticLayer static_layer_;  // the parts that have not changed since the previous frame
  std::size_t static_primitives_ = 0;
  std::size_t indices_drawn_ = 0;
  /// The layer generation and Context::binds() of the last frame drawn with the dirty region (0:
  /// none, or drawn without it), and the rectangles of that frame's moving primitives and text.
  std::uint64_t drawn_layer_ = 0;
  std::uint64_t drawn_bind_ = 0;
  PixelRect previous_moving_;
  std::vector<PixelRect> previous_text_;
  std::function<void(RenderStage)> stage_observer_;
  scene::CameraView camera_;  // of the frame being drawn
};

Renderer::Impl::Impl(Context& context) : context_(context), shader_("mesh.vert", "mesh.frag") {}

void Renderer::Impl::set_depth_bias(double bias) {
  glUniform1f(shader_.uniform("u_depth_bias"), static_cast<float>(bias));
}

void Renderer::Impl::draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4d& model,
                               const scene::Color& color, GLsizei first, GLsizei count) {
  const Eigen::Matrix4f m = model.cast<float>();
  const Eigen::Matrix3f normal = (camera_.view().block<3, 3>(0, 0) * model.block<3, 3>(0, 0))
                                     .inverse()
                                     .transpose()
                                     .cast<float>();
  glUniformMatrix4fv(shader_.uniform("u_model"), 1, GL_FALSE, m.data());
  glUniformMatrix3fv(shader_.uniform("u_normal_matrix"), 1, GL_FALSE, normal.data());
  glUniform3f(shader_.uniform("u_base"), color.r * color.r, color.g * color.g, color.b * color.b);
  glUniform1f(shader_.uniform("u_alpha"), color.a);
  indices_drawn_ += static_cast<std::size_t>(mesh.draw(first, count));
}

void Renderer::Impl::draw(const scene::Arrow& a) {
  const double length = a.vector.norm();
  if (length < 1e-9) return;
  const Eigen::Vector3d dir = a.vector / length;
  const double head = std::min(a.head_length, length / 1.5);
  const double head_radius = a.head_radius * head / a.head_length;
  const double shaft = length - head;
  const Eigen::Vector3d base = a.origin + shaft * dir;
  const int shaft_segments =
      segments_for(std::max(pixel_radius(a.origin, a.radius), pixel_radius(base, a.radius)));
  // The shaft ends a little inside the cone so no gap shows at the cone's base.
  draw_mesh(meshes_.cylinder(shaft_segments),
            along(a.origin, dir, a.radius, a.radius, shaft + 0.1 * head), a.color);
  draw_mesh(meshes_.cone(segments_for(pixel_radius(base, head_radius))),
            along(base, dir, head_radius, head_radius, head), a.color);
}

void Renderer::Impl::draw(const scene::Segment& s) {
  const Eigen::Vector3d d = s.b - s.a;
  if (d.norm() < 1e-9) return;
  const int segments =
      segments_for(std::max(pixel_radius(s.a, s.radius), pixel_radius(s.b, s.radius)));
  draw_mesh(meshes_.cylinder(segments), along(s.a, d, s.radius, s.radius, d.norm()), s.color);
}

void Renderer::Impl::draw(const scene::Sphere& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) *= s.radius;
  m.block<3, 1>(0, 3) = s.center;
  draw_mesh(meshes_.sphere(segments_for(pixel_radius(s.center, s.radius))), m, s.color);
}

void Renderer::Impl::draw(const scene::Ring& r) {
  // Around the ring, segments for the ring's own radius (its silhouette is that circle); around
  // the tube, for the tube's thickness.
  const double ring_px = pixel_radius(r.center, r.radius);
  const int segments = std::max(segments_for(ring_px), std::min(256, static_cast<int>(ring_px)));
  const int tube_segments = segments_for(pixel_radius(r.center, r.thickness));
  draw_mesh(meshes_.torus(r.thickness / r.radius, segments, tube_segments),
            along(r.center, r.normal, r.radius, r.radius, r.radius), r.color);
}

void Renderer::Impl::draw(const scene::Patch& p) {
  const int segments = segments_for(pixel_radius(p.center, p.radius));
  draw_mesh(meshes_.band(p.theta0, p.theta1, segments),
            along(p.center, p.pole, p.radius, p.radius, p.radius), p.color);
}

const scene::CameraView& Renderer::Impl::begin_frame(const scene::Scene& scene,
                                                     const RenderOptions& options) {
  // With a readout panel at the left or a table at the bottom, the figure is centred in the
  // rest: a lens shift of half the panel's size.
  const Eigen::Vector2d shift(
      text_.reserved_left(scene, options.height, type_height(options)) / options.width,
      text_.reserved_bottom(scene, options.height, type_height(options)) / options.height);
  camera_ = scene::CameraView(scene.camera, options.width, options.height, shift);

  const Eigen::Matrix4f view = camera_.view().cast<float>();
  const Eigen::Matrix4f projection = camera_.projection().cast<float>();
  glUseProgram(shader_.id());
  glUniformMatrix4fv(shader_.uniform("u_view"), 1, GL_FALSE, view.data());
  glUniformMatrix4fv(shader_.uniform("u_projection"), 1, GL_FALSE, projection.data());
  const int light_count = static_cast<int>(std::min<std::size_t>(scene.lights.size(), 4));
  for (int i = 0; i < light_count; ++i) {
    const Eigen::Vector3f d = scene.lights[i].direction.normalized().cast<float>();
    const std::string index = "[" + std::to_string(i) + "]";
    glUniform3f(shader_.uniform(("u_light_direction" + index).c_str()), d.x(), d.y(), d.z());
    glUniform1f(shader_.uniform(("u_light_intensity" + index).c_str()),
                static_cast<float>(scene.lights[i].intensity));
  }
  glUniform1i(shader_.uniform("u_light_count"), light_count);
  glUniform1f(shader_.uniform("u_ambient"), static_cast<float>(scene.ambient));
  return camera_;
}

std::vector<Renderer::Impl::TubeRanges> Renderer::Impl::stream_tubes(const scene::Scene& scene) {
  // Each tube is a range of indices; a show_hidden tube also has the ranges of its dashes.
  Mesh tube_mesh;
  auto append = [&tube_mesh](const Mesh& m) {
    const auto base = static_cast<std::uint32_t>(tube_mesh.vertices.size());
    const std::pair<GLsizei, GLsizei> range(static_cast<GLsizei>(tube_mesh.indices.size()),
                                            static_cast<GLsizei>(m.indices.size()));
    tube_mesh.vertices.insert(tube_mesh.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (std::uint32_t i : m.indices) tube_mesh.indices.push_back(base + i);
    return range;
  };
  std::vector<TubeRanges> tube_ranges;
  for (const scene::Primitive& p : scene.primitives) {
    const auto* tube = std::get_if<scene::Tube>(&p);
    if (!tube) continue;
    double radius_px = 0.0;
    for (const Eigen::Vector3d& q : tube->points) {
      radius_px = std::max(radius_px, pixel_radius(q, tube->radius));
    }
    const int segments = tube_segments_for(radius_px);
    TubeRanges ranges{append(make_tube(tube->points, tube->radius, segments)), {}};
    if (tube->show_hidden) {
      // Hidden parts: dashes of 8 tube radii with gaps of 6, a little thinner.
      for (const auto& piece : split_dashes(tube->points, 8 * tube->radius, 6 * tube->radius)) {
        ranges.dashes.push_back(append(make_tube(piece, 0.8 * tube->radius, segments)));
      }
    }
    tube_ranges.push_back(std::move(ranges));
  }
  tubes_.upload(tube_mesh);
  return tube_ranges;
}

DepthImage Renderer::Impl::render_depth(const scene::Scene& scene, const RenderOptions& options,
                                        DepthLayer layer) {
  check_size(options);
  indices_drawn_ = 0;
  depth_target_.ensure(options.width, options.height, 0);  // one sample: the exact depth
  depth_target_.bind();
  DepthImage out;
  out.width = options.width;
  out.height = options.height;
  out.view = begin_frame(scene, options);
  // Without the coincidence biases: the vector builder reads visibility from the true depth and
  // applies the biases to its paint order (build_display_list.cpp).
  set_depth_bias(0.0);
  glDisable(GL_SCISSOR_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  const std::vector<TubeRanges> tube_ranges = stream_tubes(scene);
  for (std::size_t i = 0, t = 0; i < scene.primitives.size(); ++i) {
    const scene::Primitive& p = scene.primitives[i];
    const auto* tube = std::get_if<scene::Tube>(&p);
    const auto* sphere = std::get_if<scene::Sphere>(&p);
    const bool wanted =
        layer == DepthLayer::occluders ? sphere && sphere->occluder : color_of(p).a >= 1.0f;
    if (tube) {
      const auto [first, count] = tube_ranges[t++].solid;
      if (wanted) draw_mesh(tubes_, Eigen::Matrix4d::Identity(), tube->color, first, count);
    } else if (wanted) {
      std::visit(
          [&](const auto& x) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(x)>, scene::Tube>) draw(x);
          },
          p);
    }
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  out.depth.resize(static_cast<std::size_t>(out.width) * out.height);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, out.width, out.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL's row 0 is the bottom: flip so that row 0 is the top, as in Image.
  for (int y = 0; y < out.height / 2; ++y) {
    std::swap_ranges(
        out.depth.begin() + static_cast<std::ptrdiff_t>(y) * out.width,
        out.depth.begin() + static_cast<std::ptrdiff_t>(y + 1) * out.width,
        out.depth.begin() + static_cast<std::ptrdiff_t>(out.height - 1 - y) * out.width);
  }
  return out;
}

FigureText Renderer::Impl::text_layout(const scene::Scene& scene, const RenderOptions& options) {
  check_size(options);
  return text_.layout(scene, begin_frame(scene, options), type_height(options));
}

void Renderer::Impl::check_size(const RenderOptions& options) const {
  const int limit = std::min(context_.max_size(), kMaxRenderSide);
  if (options.width < 1 || options.height < 1 || options.width > limit || options.height > limit ||
      static_cast<long>(options.width) * options.height > kMaxRenderPixels) {
    throw RenderError("image size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " is outside 1.." + std::to_string(limit) +
                      " per side or above " + std::to_string(kMaxRenderPixels) + " pixels");
  }
}

void Renderer::Impl::render(const scene::Scene& scene, const RenderOptions& options, Image& out) {
  check_size(options);
  indices_drawn_ = 0;
  if (out.width != options.width || out.height != options.height) {
    out = Image(options.width, options.height);
  }
  target_.ensure(options.width, options.height, options.samples);
  target_.bind();
  const scene::CameraView& view = begin_frame(scene, options);
  // Clearing and resolving the multisample buffer dominate a light frame on llvmpipe; both are
  // confined to the screen rectangle that can hold geometry (outside it is background).
  const PixelRect content = content_rect(scene, view);
  // Premultiplied transparent black (made straight after readback), or white.
  const float clear[4] = {options.transparent ? 0.0f : 1.0f, options.transparent ? 0.0f : 1.0f,
                          options.transparent ? 0.0f : 1.0f, options.transparent ? 0.0f : 1.0f};
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  glEnable(GL_SCISSOR_TEST);
  glScissor(content.x, content.y, content.width, content.height);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);  // every mesh is closed and wound counter-clockwise outside
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // the shader outputs premultiplied colour
  const std::vector<TubeRanges> tube_ranges = stream_tubes(scene);

  // --- Draw ---------------------------------------------------------------------------------
  // Opaque first, then translucent back to front without depth writes. With occluders (a
  // translucent sphere) and show_hidden curves, the hidden-line convention takes three more
  // passes: (1) the occluders' depth alone, then the curves' dashes where they lie behind it,
  // faint; the depth is cleared; (2) the opaque scene; (3) the occluders' depth again and the
  // curves solid where they are in front. The occluders' colour comes with the translucent pass.
  std::vector<std::size_t> opaque, translucent, occluders, hidden_curves;
  std::vector<std::size_t> tube_slot(scene.primitives.size(), 0);
  for (std::size_t i = 0, t = 0; i < scene.primitives.size(); ++i) {
    const scene::Primitive& p = scene.primitives[i];
    const auto* tube = std::get_if<scene::Tube>(&p);
    if (tube) tube_slot[i] = t++;
    const auto* sphere = std::get_if<scene::Sphere>(&p);
    if (sphere && sphere->occluder) occluders.push_back(i);
    if (tube && tube->show_hidden && tube->color.a >= 1.0f) {
      hidden_curves.push_back(i);
    } else {
      (color_of(p).a < 1.0f ? translucent : opaque).push_back(i);
    }
  }
  const Eigen::Vector3d eye = scene.camera.eye();
  std::stable_sort(translucent.begin(), translucent.end(), [&](std::size_t a, std::size_t b) {
    return (center_of(scene.primitives[a]) - eye).squaredNorm() >
           (center_of(scene.primitives[b]) - eye).squaredNorm();
  });
  // Where primitives coincide the later one wins: its depth is biased towards the eye
  // (scene/coincidence.hpp); 0 for every other primitive.
  const std::vector<double> biases = scene::coincidence_biases(scene.primitives);
  auto draw_primitive = [&](std::size_t i) {
    const scene::Primitive& p = scene.primitives[i];
    set_depth_bias(biases[i]);
    if (const auto* tube = std::get_if<scene::Tube>(&p)) {
      const auto [first, count] = tube_ranges[tube_slot[i]].solid;
      draw_mesh(tubes_, Eigen::Matrix4d::Identity(), tube->color, first, count);
    } else {
      std::visit(
          [&](const auto& x) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(x)>, scene::Tube>) draw(x);
          },
          p);
    }
  };
  auto draw_occluder_depth = [&] {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (std::size_t i : occluders) draw_primitive(i);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  };
  const bool hidden_lines = !occluders.empty() && !hidden_curves.empty();
  glDisable(GL_BLEND);  // opaque: no read-modify-write of every sample
  // The opaque primitives that the static layer holds are copied with it in place of the clear
  // (not with the hidden-line passes, which clear the depth between them).
  std::size_t first_opaque = 0;
  if (options.static_layer && !hidden_lines) {
    std::vector<const scene::Primitive*> leading;
    for (std::size_t i : opaque) leading.push_back(&scene.primitives[i]);
    std::vector<double> leading_biases;
    for (std::size_t i : opaque) leading_biases.push_back(biases[i]);
    const StaticLayerKey key{camera_.view(),  camera_.projection(), options.width, options.height,
                             options.samples, options.transparent,  scene.lights,  scene.ambient};
    first_opaque = static_layer_.prepare(key, leading, leading_biases, clear,
                                         [&](std::size_t k) { draw_primitive(opaque[k]); });
    glEnable(GL_SCISSOR_TEST);
  }
  static_primitives_ = first_opaque;
  const PixelRect whole{0, 0, options.width, options.height};
  // With the layer, only the dirty region is restored and resolved: the pixels that the moving
  // primitives (all but the layer's) cover in this frame or covered in the previous one, and the
  // previous frame's text. That frame's samples are still in target_ (the layer's outside its
  // moving rectangle) and its pixels in the default framebuffer when no one has bound another
  // buffer since (Context::binds); on the first frame of a layer both are made whole. Outside
  // the content rectangle the layer holds the background, so the whole target resolves to the
  // pixels of a clear and a resolve of the content.
  const bool dirty_region = first_opaque > 0 && options.dirty_region;
  const bool previous_held =
      dirty_region && drawn_layer_ == static_layer_.generation() && context_.binds() == drawn_bind_;
  PixelRect moving = content;
  if (dirty_region) {
    std::vector<const scene::Primitive*> rest;
    for (std::size_t k = first_opaque; k < opaque.size(); ++k) {
      rest.push_back(&scene.primitives[opaque[k]]);
    }
    for (std::size_t i : hidden_curves) rest.push_back(&scene.primitives[i]);
    for (std::size_t i : translucent) rest.push_back(&scene.primitives[i]);
    moving = screen_rect(rest, view);
    glDisable(GL_SCISSOR_TEST);  // a blit is scissored too; the copy's rectangle is explicit
    static_layer_.copy_to(target_, previous_held ? previous_moving_ : whole);
    glEnable(GL_SCISSOR_TEST);
    glScissor(moving.x, moving.y, moving.width, moving.height);
  } else if (first_opaque > 0) {
    static_layer_.copy_to(target_, content);
  } else {
    target_.bind();
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  if (hidden_lines) {
    draw_occluder_depth();
    glEnable(GL_BLEND);
    glDepthFunc(GL_GREATER);  // behind the occluder's front surface
    glDepthMask(GL_FALSE);
    for (std::size_t i : hidden_curves) {
      const auto& tube = std::get<scene::Tube>(scene.primitives[i]);
      scene::Color faint = tube.color;
      faint.a = 0.45f;
      set_depth_bias(biases[i]);
      for (const auto& [first, count] : tube_ranges[tube_slot[i]].dashes) {
        draw_mesh(tubes_, Eigen::Matrix4d::Identity(), faint, first, count);
      }
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  for (std::size_t k = first_opaque; k < opaque.size(); ++k) draw_primitive(opaque[k]);
  if (hidden_lines) draw_occluder_depth();
  for (std::size_t i : hidden_curves) draw_primitive(i);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  if (hidden_lines) glDepthFunc(GL_LEQUAL);  // the occluders' colour over their own depth
  for (std::size_t i : translucent) draw_primitive(i);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  set_depth_bias(0.0);
  end_stage(RenderStage::draw);

  // --- Resolve into the caller's buffer -----------------------------------------------------
  context_.bind_default_framebuffer(out.rgba.data(), out.width, out.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (previous_held) {
    // The previous frame's pixels stand outside these; this frame's text goes over the result.
    // Each pixel resolved once: llvmpipe's resolve costs by the pixel.
    std::vector<PixelRect> dirty = {moving, previous_moving_};
    dirty.insert(dirty.end(), previous_text_.begin(), previous_text_.end());
    for (const PixelRect& r : disjoint_union(dirty)) {
      target_.resolve_to_default(r);
    }
  } else {
    glClear(GL_COLOR_BUFFER_BIT);  // background outside the content rectangle
    target_.resolve_to_default(content);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  end_stage(RenderStage::resolve);
  std::vector<PixelRect> text = text_.draw(scene, view, type_height(options));
  if (dirty_region) {
    drawn_layer_ = static_layer_.generation();
    drawn_bind_ = context_.binds();
    previous_moving_ = moving;
    previous_text_ = std::move(text);
  } else {
    drawn_layer_ = 0;
    previous_moving_ = {};
  }
  end_stage(RenderStage::text);
  glFinish();  // OSMesa copies the default framebuffer into out.rgba
  if (options.transparent) unpremultiply(out);
  if (stage_observer_) stage_observer_(RenderStage::read_back);
}

void Renderer::Impl::end_stage(RenderStage stage) {
  if (!stage_observer_) return;
  GLint bound = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
  target_.bind();
  glFinish();
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound));
  stage_observer_(stage);
}

void Renderer::Impl::unpremultiply(Image& image) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const unsigned a = image.rgba[i + 3];
    if (a == 0 || a == 255) continue;
    for (int c = 0; c < 3; ++c) {
      image.rgba[i + c] =
          static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + a / 2) / a));
    }
  }
}

void Renderer::Impl::render_band(const std::string& text, const RenderOptions& options,
                                 int type_height, Image& out) {
  if (out.width != options.width || out.height != options.height) {
    out = Image(options.width, options.height);
  }
  context_.bind_default_framebuffer(out.rgba.data(), out.width, out.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  if (options.transparent) {
    glClearColor(0, 0, 0, 0);
  } else {
    glClearColor(1, 1, 1, 1);
  }
  glClear(GL_COLOR_BUFFER_BIT);
  text_.draw_band(text, options.width, options.height, type_height);
  glFinish();
  if (options.transparent) unpremultiply(out);
}

Renderer::Renderer(Context& context) : impl_(std::make_unique<Impl>(context)) {}
Renderer::~Renderer() = default;

void Renderer::render(const scene::Scene& scene, const RenderOptions& options, Image& out) {
  impl_->render(scene, options, out);
}

void Renderer::set_stage_observer(std::function<void(RenderStage)> observer) {
  impl_->stage_observer_ = std::move(observer);
}

std::size_t Renderer::static_primitives() const {
  return impl_->static_primitives_;
}
std::size_t Renderer::indices_drawn() const {
  return impl_->indices_drawn_;
}
PixelRect Renderer::moving_rect() const {
  return impl_->previous_moving_;
}

DepthImage Renderer::render_depth(const scene::Scene& scene, const RenderOptions& options,
                                  DepthLayer layer) {
  return impl_->render_depth(scene, options, layer);
}

FigureText Renderer::text_layout(const scene::Scene& scene, const RenderOptions& options) {
  return impl_->text_layout(scene, options);
}

void Renderer::render_band(const std::string& text, const RenderOptions& options, int type_height,
                           Image& out) {
  impl_->render_band(text, options, type_height, out);
}

}  // namespace rotviz
