#include "scene/evaluate.hpp"

#include "scene/frame_style.hpp"
#include "scene/gimbal.hpp"
#include "scene/orbit.hpp"
#include "scene/sphere_grid.hpp"
#include "scene/scene_error.hpp"

#include <cmath>

namespace rotviz::scene {
namespace {

struct Context {
  const ParameterSet& params;
  double t, frame, frames, seconds;

  Variables variables() const {
    return [this](const std::string& name) -> std::optional<Value> {
      if (name == "t") return Value::of(t);
      if (name == "frame") return Value::of(frame);
      if (name == "frames") return Value::of(frames);
      if (name == "time") return Value::of(seconds);
      return params.variable(name);
    };
  }
};

class Builder {
 public:
  Builder(const Context& ctx, Scene& out) : ctx_(ctx), vars_(ctx.variables()), out_(out) {}

  void operator()(const FrameElement& f) {
    const Eigen::Matrix3d r = f.rotation.evaluate(vars_, ctx_.params);
    const Eigen::Vector3d origin = f.origin.vector(vars_);
    const double s = f.scale.scalar(vars_);
    const FrameStyle& style = f.world ? kWorldStyle : kBodyStyle;
    for (int i = 0; i < 3; ++i) {
      add(Arrow{origin, s * r.col(i), s * style.radius, s * style.head_radius,
                s * style.head_length, parse_color(style.colors[i])});
    }
  }
  void operator()(const ArrowElement& a) {
    const Eigen::Vector3d from = a.from.vector(vars_);
    const double r = a.radius.scalar(vars_);
    add(Arrow{from, a.to.vector(vars_) - from, r, 2.6 * r, 7.0 * r, a.color});
  }
  void operator()(const AxisElement& a) {
    const Eigen::Vector3d d = a.direction.vector(vars_);
    if (!(d.norm() > 0)) throw SceneError("axis direction is zero");
    const Eigen::Vector3d u = d.normalized();
    const Eigen::Vector3d p = a.through.vector(vars_);
    const double l = a.length.scalar(vars_);
    add(Arrow{p - l * u, 2 * l * u, 0.009, 0.034, 0.1, a.color});
  }
  void operator()(const SphereElement& s) {
    add(Sphere{s.center.vector(vars_), s.radius.scalar(vars_), s.color, s.occluder});
  }
  void operator()(const TubeElement& t) {
    Tube tube{{}, t.radius.scalar(vars_), t.color, t.hidden};
    for (const Expression& p : t.points) tube.points.push_back(p.vector(vars_));
    add(tube);
  }
  void operator()(const TrailElement& t) {
    const double from = t.from.scalar(vars_), to = t.to.scalar(vars_);
    const double n = std::round(t.samples.scalar(vars_));
    if (n < 2 || n > kMaxTrailSamples) {
      throw SceneError("trail samples must lie in [2, " + std::to_string(kMaxTrailSamples) + "]");
    }
    if (std::abs(to - from) < 1e-12) return;  // nothing travelled yet
    // The rotation is evaluated once a sample: bound the frame's total before any of it.
    trail_work_ += static_cast<std::size_t>(n) * t.rotation.size();
    if (trail_work_ > kMaxTrailWork) {
      throw SceneError("the trails of one frame would evaluate more than " +
                       std::to_string(kMaxTrailWork) +
                       " expression nodes (fewer samples or simpler rotations)");
    }
    const Eigen::Vector3d point = t.point.vector(vars_);
    Tube tube{{}, t.radius.scalar(vars_), t.color, t.hidden};
    const int samples = static_cast<int>(n);
    for (int i = 0; i < samples; ++i) {
      Context at = ctx_;
      at.t = from + (to - from) * i / (samples - 1);
      const Variables v = at.variables();
      tube.points.push_back(t.rotation.evaluate(v, ctx_.params) * point);
    }
    add(tube);
  }
  void operator()(const RingElement& r) {
    add(Ring{r.center.vector(vars_), r.normal.vector(vars_), r.radius.scalar(vars_),
             r.thickness.scalar(vars_), r.color});
  }

  void operator()(const PatchElement& p) {
    const Eigen::Vector3d pole = p.pole.vector(vars_);
    const double t0 = p.theta0.scalar(vars_), t1 = p.theta1.scalar(vars_);
    if (!(pole.norm() > 0)) throw SceneError("patch pole is zero");
    if (!(0 <= t0 && t0 < t1 && t1 <= M_PI)) {
      throw SceneError("patch theta must satisfy 0 <= theta0 < theta1 <= pi");
    }
    add(Patch{p.center.vector(vars_), pole.normalized(), p.radius.scalar(vars_), t0, t1, p.color});
  }

  void operator()(const SphereGridElement& g) {
    std::vector<Primitive> parts;
    expand_sphere_grid(g, vars_, parts);
    for (Primitive& p : parts) add(std::move(p));
  }

  void operator()(const OrbitElement& o) {
    std::vector<Primitive> parts;
    expand_orbit(o, vars_, parts);
    for (Primitive& p : parts) add(std::move(p));
  }

  void operator()(const GimbalElement& g) {
    std::vector<Primitive> parts;
    expand_gimbal(g, vars_, ctx_.params, parts);
    for (Primitive& p : parts) add(std::move(p));
  }

  const Variables& variables() const { return vars_; }

 private:
  void add(Primitive p) {
    if (out_.primitives.size() >= kMaxPrimitives) {
      throw SceneError("more than " + std::to_string(kMaxPrimitives) + " primitives");
    }
    if (const auto* tube = std::get_if<Tube>(&p)) {
      points_ += tube->points.size();
      if (points_ > kMaxPointsPerFrame) {
        throw SceneError("the tubes of one frame have more than " +
                         std::to_string(kMaxPointsPerFrame) + " points");
      }
    }
    out_.primitives.push_back(std::move(p));
  }

  const Context& ctx_;
  Variables vars_;
  Scene& out_;
  std::size_t points_ = 0;      // tube points added so far (kMaxPointsPerFrame)
  std::size_t trail_work_ = 0;  // expression nodes the trails evaluate (kMaxTrailWork)
};

}  // namespace

int frame_count(const SceneDescription& d, const ParameterSet& params) {
  const Variables vars = [&](const std::string& n) { return params.variable(n); };
  const double n = d.timeline.frames.scalar(vars);
  if (!(n >= 1 && n <= kMaxFrames) || n != std::floor(n)) {
    throw SceneError(d.name + ": the frame count must be a whole number in [1, " +
                     std::to_string(kMaxFrames) + "], got " + std::to_string(n));
  }
  return static_cast<int>(n);
}

double time_of(const SceneDescription& d, int frame, int frames) {
  if (d.timeline.loop) return static_cast<double>(frame) / frames;
  return frames > 1 ? static_cast<double>(frame) / (frames - 1) : 0.0;
}

int still_frame(const SceneDescription& d, const ParameterSet& params) {
  const int frames = frame_count(d, params);
  const Variables vars = [&](const std::string& n) { return params.variable(n); };
  const double s = std::clamp(d.timeline.still.scalar(vars), 0.0, 1.0);
  const int last = d.timeline.loop ? frames : frames - 1;
  return std::min(frames - 1, static_cast<int>(std::lround(s * last)));
}

Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame) {
  const int frames = frame_count(d, params);
  if (frame < 0 || frame >= frames) {
    throw SceneError(d.name + ": frame " + std::to_string(frame) + " is outside 0.." +
                     std::to_string(frames - 1));
  }
  const Context ctx{params, time_of(d, frame, frames), static_cast<double>(frame),
                    static_cast<double>(frames), frame / d.timeline.fps};
  Scene s;
  s.camera.projection = params.text("camera.projection") == "orthographic"
                            ? Projection::orthographic
                            : Projection::perspective;
  s.camera.azimuth = params.number("camera.azimuth");
  s.camera.elevation = params.number("camera.elevation");
  s.camera.distance = params.number("camera.distance");
  s.camera.fov_y = params.number("camera.fov");
  s.camera.target = std::get<Eigen::Vector3d>(params.get("camera.target"));
  s.lights = d.lights;
  s.ambient = d.ambient;
  Builder build(ctx, s);
  for (const Element& e : d.elements) {
    try {
      if (e.visible.scalar(build.variables()) == 0.0) continue;
      std::visit(build, e.shape);
    } catch (const SceneError& err) {
      throw SceneError(e.where + ": " + err.what());
    }
  }
  return s;
}

}  // namespace rotviz::scene
