#include "scene/evaluate.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/frame_style.hpp"
#include "scene/gimbal.hpp"
#include "scene/orbit.hpp"
#include "scene/readout.hpp"
#include "scene/scene_error.hpp"
#include "scene/sphere_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rotviz::scene {
namespace {

/// A data trail keeps a sample's point when it lies at least this far (times the point's
/// distance from the origin) from the point kept before: a third of a pixel at 1920×1080 for
/// the unit sphere seen from the default camera (distance 6, 30° field of view: 337 pixels a
/// unit), so thinning a trail of far more samples than pixels changes no pixel's worth of shape.
constexpr double kTrailThinning = 1e-3;

struct Context {
  const ParameterSet& params;
  const TrackValues& tracks;
  const Definitions& definitions;
  WorkBudget* budget;  // the frame's, shared by the copies a trail makes for its samples
  double t, frame, frames, seconds;
  double span;  // seconds from t = 0 to t = 1: tracks are read at t · span (a trail's τ too)

  Variables variables() const {
    return [this](const std::string& name) -> std::optional<Value> {
      if (name == "t") return Value::of(t);
      if (name == "frame") return Value::of(frame);
      if (name == "frames") return Value::of(frames);
      if (name == "time") return Value::of(seconds);
      if (std::optional<Value> v = tracks.variable(name, t * span)) return v;
      if (std::optional<Value> v = params.variable(name)) return v;
      // A definition is evaluated with these variables, so inside a trail it sees the trail's t.
      return definitions.value(name, variables(), budget);
    };
  }
};

// A boolean parameter every parsed scene has; `fallback` for a description built by hand.
bool switched_on(const ParameterSet& params, const char* name, bool fallback) {
  for (const ParameterSpec& spec : params.specs()) {
    if (spec.name == name) return std::get<bool>(params.get(name));
  }
  return fallback;
}

class Builder {
 public:
  Builder(const Context& ctx, bool labels, Scene& out)
      : ctx_(ctx), vars_(ctx.variables()), labels_(labels), out_(out) {}

  void operator()(const FrameElement& f) {
    ctx_.budget->charge(f.rotation.size());
    const Eigen::Matrix3d r = f.rotation.evaluate(vars_, ctx_.params);
    const Eigen::Vector3d origin = f.origin.vector(vars_);
    const double s = f.scale.scalar(vars_);
    const FrameStyle& style = f.world ? kWorldStyle : kBodyStyle;
    for (int i = 0; i < 3; ++i) {
      add(Arrow{origin, s * r.col(i), s * style.radius, s * style.head_radius,
                s * style.head_length, parse_color(style.colors[i])});
      label(f.labels[i], origin + s * r.col(i), r.col(i), parse_color(style.colors[i]));
    }
  }
  void operator()(const ArrowElement& a) {
    const Eigen::Vector3d from = a.from.vector(vars_);
    const double r = a.radius.scalar(vars_);
    const Eigen::Vector3d to = a.to.vector(vars_);
    add(Arrow{from, to - from, r, 2.6 * r, 7.0 * r, a.color});
    label(a.label, to, to - from, a.color);
  }
  void operator()(const AxisElement& a) {
    const Eigen::Vector3d d = a.direction.vector(vars_);
    if (!(d.norm() > 0)) throw SceneError("axis direction is zero");
    const Eigen::Vector3d u = d.normalized();
    const Eigen::Vector3d p = a.through.vector(vars_);
    const double l = a.length.scalar(vars_);
    add(Arrow{p - l * u, 2 * l * u, 0.009, 0.034, 0.1, a.color});
    label(a.label, p + l * u, u, a.color);
  }
  void operator()(const SphereElement& s) {
    const Eigen::Vector3d c = s.center.vector(vars_);
    const double r = s.radius.scalar(vars_);
    add(Sphere{c, r, s.color, s.occluder});
    const Eigen::Vector3d out = c.norm() > 0 ? c.normalized() : Eigen::Vector3d::Zero();
    label(s.label, c + r * out, out, s.color);
  }
  void operator()(const TubeElement& t) {
    Tube tube{{}, t.radius.scalar(vars_), t.color, t.hidden};
    for (const Expression& p : t.points) tube.points.push_back(p.vector(vars_));
    add(tube);
  }
  void operator()(const TrailElement& t) {
    const double from = t.from.scalar(vars_), to = t.to.scalar(vars_);
    if (t.rotation.kind == RotationSpec::Kind::track) {
      if (const DataTrack* data = ctx_.tracks.data(t.rotation.track)) {
        data_trail(t, *data, from, to);
        return;
      }
    }
    const double n = std::round(t.samples.scalar(vars_));
    if (n < 2 || n > kMaxTrailSamples) {
      throw SceneError("trail samples must lie in [2, " + std::to_string(kMaxTrailSamples) + "]");
    }
    if (std::abs(to - from) < 1e-12) return;  // nothing travelled yet
    count_trail_work(static_cast<std::size_t>(n), t.rotation);
    const Eigen::Vector3d point = t.point.vector(vars_);
    Tube tube{{}, t.radius.scalar(vars_), t.color, t.hidden};
    const int samples = static_cast<int>(n);
    for (int i = 0; i < samples; ++i) {
      Context at = ctx_;
      at.t = from + (to - from) * i / (samples - 1);
      const Variables v = at.variables();
      tube.points.push_back(t.rotation.evaluate(v, ctx_.params) * point);
    }
    const Eigen::Vector3d& middle = tube.points[tube.points.size() / 2];
    label(t.label, middle, middle, t.color);
    add(std::move(tube));
  }
  void operator()(const RingElement& r) {
    const Ring ring{r.center.vector(vars_), r.normal.vector(vars_), r.radius.scalar(vars_),
                    r.thickness.scalar(vars_), r.color};
    add(ring);
    if (!r.label.empty() && ring.normal.norm() > 0) {
      // The ring's highest point: world z projected into its plane (x when the ring is level).
      const Eigen::Vector3d n = ring.normal.normalized();
      Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - n.z() * n;
      if (up.norm() < 1e-6) up = Eigen::Vector3d::UnitX() - n.x() * n;
      up.normalize();
      label(r.label, ring.center + (ring.radius + ring.thickness) * up, up, r.color);
    }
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
    if (labels_) {
      for (Label& l : orbit_labels(o, vars_, ctx_.params)) add(std::move(l));
    }
  }

  void operator()(const QuaternionPathElement& e) {
    const int samples = e.samples.count(vars_, "quaternion_path samples", 2, kMaxTrailSamples);
    const bool moving = e.from.scalar(vars_) != e.to.scalar(vars_);
    count_trail_work(moving ? static_cast<std::size_t>(samples) : 1, e.rotation);
    // q(τ): the rotation's quaternion with the scene's expressions read at time τ, as a trail.
    const QuaternionAt q_at = [&](double tau) {
      Context at = ctx_;
      at.t = tau;
      return e.rotation.quaternion(at.variables(), ctx_.params);
    };
    std::vector<Primitive> parts;
    expand_quaternion_path(e, vars_, samples, q_at, parts);
    for (Primitive& p : parts) add(std::move(p));
    if (labels_) {
      ctx_.budget->charge(e.rotation.size());  // q at the path's end, once more
      for (Label& l : quaternion_path_labels(e, vars_, ctx_.params, q_at)) add(std::move(l));
    }
  }

  void operator()(const GimbalElement& g) {
    // The rotation is evaluated twice: for the rings and for the labels.
    if (g.rotation) ctx_.budget->charge(saturating_multiply(2, g.rotation->size()));
    std::vector<Primitive> parts;
    expand_gimbal(g, vars_, ctx_.params, parts);
    for (Primitive& p : parts) add(std::move(p));
    if (labels_) {
      for (Label& l : gimbal_labels(g, vars_, ctx_.params)) add(std::move(l));
    }
  }

  void operator()(const LabelElement& l) {
    label(l.text, l.at.vector(vars_), l.away.vector(vars_), l.color);
  }

  const Variables& variables() const { return vars_; }

 private:
  // The trail of a data track: R(s0) · p, then R_i · p for every logged sample strictly between
  // s0 and s1 (track seconds of the trail's from and to), then R(s1) · p: the samples
  // themselves, not a resampled path, thinned so that a kept point lies at least
  // kTrailThinning · |p| from the one kept before it (the last point is always kept). One unit of
  // work a sample visited.
  void data_trail(const TrailElement& t, const DataTrack& data, double from, double to) {
    double s0 = from * ctx_.span, s1 = to * ctx_.span;
    if (s1 < s0) std::swap(s0, s1);
    if (!(s1 - s0 > 1e-12)) return;  // nothing travelled yet
    const auto [first, last] = data.inside(s0, s1);
    ctx_.budget->charge(last - first + 2);
    const Eigen::Vector3d point = t.point.vector(vars_);
    const double min_step = kTrailThinning * point.norm();
    Tube tube{{}, t.radius.scalar(vars_), t.color, t.hidden};
    auto point_at = [&](const so3::Quaternion& q) { return so3::act(q, point); };
    tube.points.push_back(point_at(data.at(s0)));
    for (std::size_t i = first; i < last; ++i) {
      const Eigen::Vector3d p = point_at(data.rotations[i]);
      if ((p - tube.points.back()).norm() >= min_step) tube.points.push_back(p);
    }
    const Eigen::Vector3d end = point_at(data.at(s1));
    if (tube.points.size() > 1 && (end - tube.points.back()).norm() < min_step)
      tube.points.back() = end;
    else
      tube.points.push_back(end);
    const Eigen::Vector3d& middle = tube.points[tube.points.size() / 2];
    label(t.label, middle, middle, t.color);
    add(std::move(tube));
  }

  // A trail's rotation is evaluated once a sample: bound the frame's total before any of it.
  void count_trail_work(std::size_t samples, const RotationSpec& rotation) {
    const std::size_t work = saturating_multiply(samples, rotation.size());
    trail_work_ = saturating_add(trail_work_, work);
    if (trail_work_ > kMaxTrailWork) {
      throw SceneError("the trails of one frame would evaluate more than " +
                       std::to_string(kMaxTrailWork) +
                       " expression nodes (fewer samples or simpler rotations)");
    }
    ctx_.budget->charge(work);
  }
  void label(const TextTemplate& text, const Eigen::Vector3d& anchor, const Eigen::Vector3d& away,
             const Color& color) {
    if (labels_ && !text.empty()) add(Label{anchor, away, text.format(vars_, ctx_.params), color});
  }
  void add(Label l) {
    if (out_.labels.size() >= kMaxLabels) {
      throw SceneError("more than " + std::to_string(kMaxLabels) + " labels");
    }
    if (l.text.size() > kMaxLabelBytes) {
      throw SceneError("a label of " + std::to_string(l.text.size()) + " bytes; the limit is " +
                       std::to_string(kMaxLabelBytes));
    }
    l.color = ink(l.color);
    out_.labels.push_back(std::move(l));
  }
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
  bool labels_;
  Scene& out_;
  std::size_t points_ = 0;      // tube points added so far (kMaxPointsPerFrame)
  std::size_t trail_work_ = 0;  // expression nodes the trails evaluate (kMaxTrailWork)
};

// A camera parameter through the tracks; every parsed scene declares them.
Value camera_value(const Variables& vars, const char* name) {
  const std::optional<Value> v = vars(name);
  if (!v) throw SceneError(std::string("the scene has no parameter '") + name + "'");
  return *v;
}

// The start of the paths of `d`'s errors: its file, or its name for a description built in code.
const std::string& origin_of(const SceneDescription& d) {
  return d.origin.empty() ? d.name : d.origin;
}

// The names an expression of `d` may read at a frame (did_you_mean.hpp's bound picks among them).
std::vector<std::string> names_in_scope(const SceneDescription& d, const ParameterSet& params) {
  std::vector<std::string> names = {"t", "frame", "frames", "time", "pi", "tau", "deg"};
  for (const ParameterSpec& p : params.specs()) names.push_back(p.name);
  for (const auto& entry : d.definitions.expressions) names.push_back(entry.first);
  return names;
}

// `e` placed at `where`, an unknown name with the close names of the scene.
SceneError placed_error(const std::string& where, const SceneError& e, const SceneDescription& d,
                        const ParameterSet& params) {
  if (const auto* unknown = dynamic_cast<const UnknownName*>(&e)) {
    return placed(where, SceneError(std::string(e.what()) +
                                    did_you_mean(unknown->name(), names_in_scope(d, params))));
  }
  return placed(where, e);
}

}  // namespace

int frame_count(const SceneDescription& d, const ParameterSet& params) {
  const Variables vars = [&](const std::string& n) { return params.variable(n); };
  const std::string key = d.timeline.duration ? "duration" : "frames";
  const std::string where = origin_of(d) + ".timeline." + key;
  try {
    if (d.timeline.duration) {
      const double seconds = d.timeline.duration->scalar(vars);
      const double n = std::round(seconds * d.timeline.fps) + (d.timeline.loop ? 0 : 1);
      if (!(seconds > 0 && n >= 1 && n <= kMaxFrames)) {
        throw SceneError(where + ": the duration must be positive and give 1.." +
                         std::to_string(kMaxFrames) + " frames at " +
                         std::to_string(d.timeline.fps) + " fps, got " + std::to_string(seconds) +
                         " s");
      }
      return static_cast<int>(n);
    }
    const double n = d.timeline.frames.scalar(vars);
    if (!(n >= 1 && n <= kMaxFrames) || n != std::floor(n)) {
      throw SceneError(where + ": the frame count must be a whole number in [1, " +
                       std::to_string(kMaxFrames) + "], got " + std::to_string(n));
    }
    return static_cast<int>(n);
  } catch (const UnknownName& e) {
    // The frame's own variables exist only once the frame count is known.
    static const std::vector<std::string> per_frame = {"t", "frame", "frames", "time"};
    if (std::find(per_frame.begin(), per_frame.end(), e.name()) == per_frame.end()) {
      throw placed_error(where, e, d, params);
    }
    throw placed(where, SceneError(std::string(e.what()) + ": '" + e.name() +
                                   "' is a variable of each frame, and \"" + key +
                                   "\" decides how many frames there are, so it is read before "
                                   "any frame: use parameters and numbers here"));
  }
}

double time_of(const SceneDescription& d, int frame, int frames) {
  if (d.timeline.loop) return static_cast<double>(frame) / frames;
  return frames > 1 ? static_cast<double>(frame) / (frames - 1) : 0.0;
}

namespace {

// round(t · last) with last = frames (a loop) or frames − 1, at most frames − 1. Precondition:
// t in [0, 1].
int nearest_frame(const SceneDescription& d, int frames, double t) {
  const int last = d.timeline.loop ? frames : frames - 1;
  return std::min(frames - 1, static_cast<int>(std::lround(t * last)));
}

std::string number_text(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

}  // namespace

int still_frame(const SceneDescription& d, const ParameterSet& params) {
  const Variables vars = [&](const std::string& n) { return params.variable(n); };
  const double s = std::clamp(d.timeline.still.scalar(vars), 0.0, 1.0);
  return nearest_frame(d, frame_count(d, params), s);
}

int frame_at_t(const SceneDescription& d, const ParameterSet& params, double t) {
  if (!(t >= 0.0 && t <= 1.0))
    throw SceneError(origin_of(d) + ": t = " + number_text(t) +
                     " is outside 0..1 (the normalized time of the timeline)");
  return nearest_frame(d, frame_count(d, params), t);
}

int frame_at_time(const SceneDescription& d, const ParameterSet& params, double seconds) {
  const int frames = frame_count(d, params);
  const double frame = std::round(seconds * d.timeline.fps);
  if (!(frame >= 0.0 && frame <= frames - 1))
    throw SceneError(origin_of(d) + ": time = " + number_text(seconds) + " s is outside 0.." +
                     number_text((frames - 1) / d.timeline.fps) + " s (frames 0.." +
                     std::to_string(frames - 1) + " at " + number_text(d.timeline.fps) + " fps)");
  return static_cast<int>(frame);
}

Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame,
               const StopCheck& stop) {
  WorkBudget budget(stop);
  return evaluate(d, params, frame, budget);
}

Scene evaluate(const SceneDescription& d, const ParameterSet& params, int frame,
               WorkBudget& budget) {
  const int frames = frame_count(d, params);
  if (frame < 0 || frame >= frames) {
    throw SceneError(origin_of(d) + ": frame " + std::to_string(frame) + " is outside 0.." +
                     std::to_string(frames - 1));
  }
  const TrackValues tracks(d.timeline, params);
  const int last = d.timeline.loop ? frames : frames - 1;
  const Context ctx{params,
                    tracks,
                    d.definitions,
                    &budget,
                    time_of(d, frame, frames),
                    static_cast<double>(frame),
                    static_cast<double>(frames),
                    frame / d.timeline.fps,
                    last / d.timeline.fps};
  Scene s;
  Builder build(ctx, switched_on(params, "labels", true), s);
  const Variables& vars = build.variables();  // the camera's parameters may have tracks
  s.camera.projection = params.text("camera.projection") == "orthographic"
                            ? Projection::orthographic
                            : Projection::perspective;
  s.camera.azimuth = camera_value(vars, "camera.azimuth").scalar;
  s.camera.elevation = camera_value(vars, "camera.elevation").scalar;
  s.camera.distance = camera_value(vars, "camera.distance").scalar;
  s.camera.fov_y = camera_value(vars, "camera.fov").scalar;
  s.camera.target = camera_value(vars, "camera.target").vector;
  s.lights = d.lights;
  s.ambient = d.ambient;
  for (const Element& e : d.elements) {
    budget.check_stop();
    try {
      if (e.visible.scalar(build.variables()) == 0.0) continue;
      std::visit(build, e.shape);
    } catch (const SceneError& err) {
      throw placed_error(e.where, err, d, params);
    }
  }
  if (switched_on(params, "title", true)) {
    s.title = d.title;
    s.table = d.table;
    try {
      s.caption = d.caption.format(build.variables(), params);
    } catch (const SceneError& err) {
      throw placed_error(origin_of(d) + ".caption", err, d, params);
    }
  }
  if (d.readout && switched_on(params, "readout", false)) {
    try {
      budget.charge(d.readout->rotation.size());
      s.readout = make_readout(d.readout->rotation.evaluate(build.variables(), params),
                               resolve_sequence(d.readout->sequence, params), d.readout->distance);
    } catch (const SceneError& err) {
      throw placed_error(origin_of(d) + ".readout", err, d, params);
    }
  }
  return s;
}

}  // namespace rotviz::scene
