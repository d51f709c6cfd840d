#include "render/renderer.hpp"

#include "render/render_error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotviz {
namespace {

// Mesh resolutions: smooth silhouettes at 4K, cheap at 720p.
constexpr int kRoundSegments = 48;
constexpr int kSphereRings = 32;
constexpr int kTorusSegments = 128;
constexpr int kTorusTubeSegments = 24;
constexpr int kTubeSegments = 16;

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
  } visitor;
  return std::visit(visitor, p);
}

const scene::Color& color_of(const scene::Primitive& p) {
  return std::visit([](const auto& x) -> const scene::Color& { return x.color; }, p);
}

}  // namespace

Renderer::Renderer(Context& context)
    : context_(context),
      shader_("mesh.vert", "mesh.frag"),
      cylinder_(make_cylinder(kRoundSegments)),
      cone_(make_cone(kRoundSegments)),
      sphere_(make_sphere(kSphereRings, kRoundSegments)) {}

const GpuMesh& Renderer::torus(double minor) {
  const int key = std::clamp(static_cast<int>(std::lround(minor * 1000)), 1, 999);
  auto it = tori_.find(key);
  if (it == tori_.end()) {
    it = tori_.emplace(key, GpuMesh(make_torus(key / 1000.0, kTorusSegments, kTorusTubeSegments)))
             .first;
  }
  return it->second;
}

void Renderer::draw_mesh(const GpuMesh& mesh, const Eigen::Matrix4d& model,
                         const scene::Color& color, GLsizei first, GLsizei count) {
  const Eigen::Matrix4f m = model.cast<float>();
  const Eigen::Matrix3f normal =
      (view_.block<3, 3>(0, 0) * model.block<3, 3>(0, 0)).inverse().transpose().cast<float>();
  glUniformMatrix4fv(shader_.uniform("u_model"), 1, GL_FALSE, m.data());
  glUniformMatrix3fv(shader_.uniform("u_normal_matrix"), 1, GL_FALSE, normal.data());
  glUniform4f(shader_.uniform("u_color"), color.r, color.g, color.b, color.a);
  mesh.draw(first, count);
}

void Renderer::draw(const scene::Arrow& a) {
  const double length = a.vector.norm();
  if (length < 1e-9) return;
  const Eigen::Vector3d dir = a.vector / length;
  const double head = std::min(a.head_length, length / 1.5);
  const double head_radius = a.head_radius * head / a.head_length;
  const double shaft = length - head;
  // The shaft ends a little inside the cone so no gap shows at the cone's base.
  draw_mesh(cylinder_, along(a.origin, dir, a.radius, a.radius, shaft + 0.1 * head), a.color);
  draw_mesh(cone_, along(a.origin + shaft * dir, dir, head_radius, head_radius, head), a.color);
}

void Renderer::draw(const scene::Segment& s) {
  const Eigen::Vector3d d = s.b - s.a;
  if (d.norm() < 1e-9) return;
  draw_mesh(cylinder_, along(s.a, d, s.radius, s.radius, d.norm()), s.color);
}

void Renderer::draw(const scene::Sphere& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) *= s.radius;
  m.block<3, 1>(0, 3) = s.center;
  draw_mesh(sphere_, m, s.color);
}

void Renderer::draw(const scene::Ring& r) {
  draw_mesh(torus(r.thickness / r.radius), along(r.center, r.normal, r.radius, r.radius, r.radius),
            r.color);
}

void Renderer::render(const scene::Scene& scene, const RenderOptions& options, Image& out) {
  const int limit = std::min(context_.max_size(), kMaxRenderSide);
  if (options.width < 1 || options.height < 1 || options.width > limit || options.height > limit ||
      static_cast<long>(options.width) * options.height > kMaxRenderPixels) {
    throw RenderError("image size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " is outside 1.." + std::to_string(limit) +
                      " per side or above " + std::to_string(kMaxRenderPixels) + " pixels");
  }
  if (out.width != options.width || out.height != options.height) {
    out = Image(options.width, options.height);
  }
  target_.ensure(options.width, options.height, options.samples);
  target_.bind();

  // --- Frame state --------------------------------------------------------------------------
  if (options.transparent) {
    glClearColor(0, 0, 0, 0);  // premultiplied transparent black; made straight after readback
  } else {
    glClearColor(1, 1, 1, 1);
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);  // every mesh is closed and wound counter-clockwise outside
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // the shader outputs premultiplied colour

  view_ = scene.camera.view();
  const Eigen::Matrix4f view = view_.cast<float>();
  const Eigen::Matrix4f projection =
      scene.camera.projection_matrix(static_cast<double>(options.width) / options.height)
          .cast<float>();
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

  // --- Tubes: one streamed buffer for the whole frame ---------------------------------------
  Mesh tube_mesh;
  std::vector<std::pair<GLsizei, GLsizei>> tube_ranges;  // first index, count per primitive
  for (const scene::Primitive& p : scene.primitives) {
    const auto* tube = std::get_if<scene::Tube>(&p);
    if (!tube) continue;
    Mesh m = make_tube(tube->points, tube->radius, kTubeSegments);
    const auto base = static_cast<std::uint32_t>(tube_mesh.vertices.size());
    tube_ranges.emplace_back(static_cast<GLsizei>(tube_mesh.indices.size()),
                             static_cast<GLsizei>(m.indices.size()));
    tube_mesh.vertices.insert(tube_mesh.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (std::uint32_t i : m.indices) tube_mesh.indices.push_back(base + i);
  }
  tubes_.upload(tube_mesh);

  // --- Draw: opaque first, then translucent back to front without depth writes --------------
  std::vector<std::size_t> opaque, translucent;
  std::vector<std::size_t> tube_slot(scene.primitives.size(), 0);
  for (std::size_t i = 0, t = 0; i < scene.primitives.size(); ++i) {
    if (std::holds_alternative<scene::Tube>(scene.primitives[i])) tube_slot[i] = t++;
    (color_of(scene.primitives[i]).a < 1.0f ? translucent : opaque).push_back(i);
  }
  const Eigen::Vector3d eye = scene.camera.eye();
  std::stable_sort(translucent.begin(), translucent.end(), [&](std::size_t a, std::size_t b) {
    return (center_of(scene.primitives[a]) - eye).squaredNorm() >
           (center_of(scene.primitives[b]) - eye).squaredNorm();
  });
  auto draw_primitive = [&](std::size_t i) {
    const scene::Primitive& p = scene.primitives[i];
    if (const auto* tube = std::get_if<scene::Tube>(&p)) {
      const auto [first, count] = tube_ranges[tube_slot[i]];
      draw_mesh(tubes_, Eigen::Matrix4d::Identity(), tube->color, first, count);
    } else {
      std::visit(
          [&](const auto& x) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(x)>, scene::Tube>) draw(x);
          },
          p);
    }
  };
  for (std::size_t i : opaque) draw_primitive(i);
  glDepthMask(GL_FALSE);
  for (std::size_t i : translucent) draw_primitive(i);
  glDepthMask(GL_TRUE);

  // --- Resolve into the caller's buffer -----------------------------------------------------
  context_.bind_default_framebuffer(out.rgba.data(), out.width, out.height);
  target_.resolve_to_default();
  glFinish();
  if (options.transparent) {  // premultiplied → straight alpha, as PNG expects
    for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
      const unsigned a = out.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c) {
        out.rgba[i + c] = static_cast<std::uint8_t>(std::min(255u, (out.rgba[i + c] * 255u + a / 2) / a));
      }
    }
  }
}

}  // namespace rotviz
