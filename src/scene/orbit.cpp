#include "scene/orbit.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "so3/so3.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace rotviz::scene {
namespace {

// p(τ) = exp(ω̂ · angle · τ) p for τ in [from, to].
struct Path {
  Eigen::Vector3d u, p;
  double angle, from, to;
  Eigen::Vector3d at(double tau) const { return so3::rot(u, angle * tau) * p; }
};

Path path_of(const OrbitElement& o, const Variables& vars) {
  const Eigen::Vector3d axis = o.axis.vector(vars);
  if (!(axis.norm() > 0)) throw SceneError("orbit axis ω is zero");
  return {axis.normalized(), o.point.vector(vars), o.angle.scalar(vars),
          std::clamp(o.from.scalar(vars), 0.0, 1.0), std::clamp(o.to.scalar(vars), 0.0, 1.0)};
}

}  // namespace

const FieldTable& orbit_fields() {
  static const FieldTable t{
      "orbit",
      "the orbit p(τ) = exp(ω̂ · angle · τ) p of a point under a constant angular velocity",
      {element_type_field("orbit"), element_visible_field(),
       Field("axis", FieldKind::vector, "ω's direction (non-zero)").needed(),
       Field("angle", FieldKind::scalar, "the angle turned at τ = 1").defaults("2 * pi"),
       Field("point", FieldKind::vector, "p = p(0)").needed(),
       Field("from", FieldKind::scalar, "the first τ drawn").defaults("0"),
       Field("to", FieldKind::scalar, "the last τ drawn").defaults("t"),
       Field("samples", FieldKind::scalar, "points along the curve")
           .defaults("128")
           .between(2, kMaxOrbitSamples),
       Field("ticks", FieldKind::scalar, "marks at τ = k / ticks")
           .defaults("12")
           .between(0, kMaxOrbitMarks),
       Field("arrows", FieldKind::scalar, "arrowheads along the drawn part")
           .defaults("2")
           .between(0, kMaxOrbitMarks),
       Field("radius", FieldKind::scalar, "the curve's tube radius").defaults("0.012"),
       Field("color", FieldKind::color, "the curve, its marks and R p").defaults("warning"),
       Field("marker_color", FieldKind::color, "the marker of p").defaults("point"),
       Field("labels", FieldKind::texts, "the texts beside p and R p").sized(2)}};
  return t;
}

OrbitElement parse_orbit(const nlohmann::json& j, const std::string& where) {
  const FieldTable& t = orbit_fields();
  OrbitElement o;
  o.axis = t.expression(j, "axis", where);
  o.point = t.expression(j, "point", where);
  o.angle = t.expression(j, "angle", where);
  o.from = t.expression(j, "from", where);
  o.to = t.expression(j, "to", where);
  o.samples = t.expression(j, "samples", where);
  o.ticks = t.expression(j, "ticks", where);
  o.arrows = t.expression(j, "arrows", where);
  o.radius = t.expression(j, "radius", where);
  o.color = t.color(j, "color", where);
  o.marker_color = t.color(j, "marker_color", where);
  t.texts(j, "labels", o.labels, where);
  return o;
}

void expand_orbit(const OrbitElement& o, const Variables& vars, std::vector<Primitive>& out) {
  const Path path = path_of(o, vars);
  const double angle = path.angle, from = path.from, to = path.to;
  const int samples = o.samples.count(vars, "orbit samples", 2, kMaxOrbitSamples);
  const int ticks = o.ticks.count(vars, "orbit ticks", 0, kMaxOrbitMarks);
  const int arrows = o.arrows.count(vars, "orbit arrows", 0, kMaxOrbitMarks);
  const double r = o.radius.scalar(vars);
  if (!(r > 0)) throw SceneError("orbit radius must be > 0");
  auto at = [&](double tau) { return path.at(tau); };
  // The velocity ṗ = ω × p (the lecture's ṗ = ω̂ p), for the arrowheads' direction.
  auto velocity = [&](double tau) -> Eigen::Vector3d { return (angle * path.u).cross(at(tau)); };

  if (to > from) {
    Tube curve{{}, r, o.color, true};
    for (int i = 0; i < samples; ++i)
      curve.points.push_back(at(from + (to - from) * i / (samples - 1)));
    out.push_back(std::move(curve));
    for (int k = 0; k < arrows; ++k) {
      const double tau = from + (to - from) * (k + 0.5) / arrows;
      const Eigen::Vector3d v = velocity(tau);
      if (!(v.norm() > 1e-12)) continue;  // p on the axis: it does not move
      const double head = 11 * r;
      // All head: the shaft has length 0, the cone is centred on the curve.
      out.push_back(Arrow{at(tau) - 0.5 * head * v.normalized(), head * v.normalized(), r, 4 * r,
                          head, o.color});
    }
  }
  for (int k = 0; k <= ticks && ticks > 0; ++k) {
    const double tau = static_cast<double>(k) / ticks;
    if (tau < from - 1e-12 || tau > to + 1e-12) continue;
    out.push_back(Sphere{at(tau), 1.7 * r, o.color, false});
  }
  out.push_back(Sphere{at(from), 3.5 * r, o.marker_color, false});        // p
  if (to > from) out.push_back(Sphere{at(to), 3.5 * r, o.color, false});  // R p, the curve's colour
}

std::vector<Label> orbit_labels(const OrbitElement& o, const Variables& vars,
                                const ParameterSet& params) {
  const Path path = path_of(o, vars);
  std::vector<Label> out;
  const double marker = 3.5 * o.radius.scalar(vars);
  auto label = [&](const TextTemplate& text, double tau, const Color& color) {
    if (text.empty()) return;
    const Eigen::Vector3d q = path.at(tau);
    const Eigen::Vector3d out_dir = q.norm() > 0 ? q.normalized() : Eigen::Vector3d::UnitZ();
    out.push_back({q + marker * out_dir, out_dir, text.format(vars, params), color});
  };
  label(o.labels[0], path.from, o.marker_color);
  if (path.to > path.from) label(o.labels[1], path.to, o.color);
  return out;
}

}  // namespace rotviz::scene
