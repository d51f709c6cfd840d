#include "scene/quaternion_path.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

namespace rotviz::scene {
namespace {

so3::Quaternion negate(const so3::Quaternion& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}

struct Picture {
  StereographicChart chart;
  Eigen::Vector3d center;
  double radius;
  Eigen::Vector3d at(const so3::Quaternion& q) const { return center + radius * chart.project(q); }
};

Picture picture_of(const QuaternionPathElement& e, const Variables& vars) {
  const Eigen::Vector3d n = e.pole.vector(vars);
  if (!(n.norm() > 0)) throw SceneError("quaternion_path pole is zero");
  const double radius = e.radius.scalar(vars);
  if (!(radius > 0)) throw SceneError("quaternion_path radius must be > 0");
  return {StereographicChart(n.normalized()), e.center.vector(vars), radius};
}

struct Span {
  double from, to;
};

Span span_of(const QuaternionPathElement& e, const Variables& vars) {
  return {e.from.scalar(vars), e.to.scalar(vars)};
}

}  // namespace

StereographicChart::StereographicChart(const Eigen::Vector3d& n) : n_(n) {
  assert(std::abs(n.norm() - 1.0) <= 1e-9 && "StereographicChart: the pole must be a unit vector");
  int least = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(n[i]) < std::abs(n[least])) least = i;
  }
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(least);
  e2_ = (a - a.dot(n) * n).normalized();
  e3_ = n.cross(e2_);
}

double StereographicChart::distance_to_pole(const so3::Quaternion& q) const {
  return 1.0 - q.vec().dot(n_);
}

Eigen::Vector3d StereographicChart::project(const so3::Quaternion& q) const {
  const Eigen::Vector3d v = q.vec();
  return Eigen::Vector3d(q.w, v.dot(e2_), v.dot(e3_)) / distance_to_pole(q);
}

const FieldTable& quaternion_path_fields() {
  static const FieldTable t{
      "quaternion_path",
      "the path of the unit quaternions ±q(τ) of a rotation, stereographically projected from "
      "S³ into space",
      {element_type_field("quaternion_path"), element_visible_field(),
       Field("rotation", FieldKind::rotation,
             "R(τ), written as rotvec, axis_angle, quat, identity or a compose of them")
           .needed(),
       Field("pole", FieldKind::vector, "the projection pole's vector part n").defaults("[1, 0, 0]"),
       Field("center", FieldKind::vector, "the picture's origin").defaults("[0, 0, 0]"),
       Field("radius", FieldKind::scalar, "the image of the great sphere q ⊥ (0, n)").defaults("1"),
       Field("from", FieldKind::scalar, "the first τ drawn").defaults("0"),
       Field("to", FieldKind::scalar, "the last τ drawn").defaults("t"),
       Field("samples", FieldKind::scalar, "points along the paths")
           .defaults("256")
           .between(2, kMaxTrailSamples),
       Field("thickness", FieldKind::scalar, "the curves' tube radius").defaults("0.014"),
       Field("color", FieldKind::color, "q's path").defaults("warning"),
       Field("antipode_color", FieldKind::color, "−q's path").defaults("point"),
       Field("labels", FieldKind::texts, "the texts beside q and −q").sized(2)}};
  return t;
}

QuaternionPathElement parse_quaternion_path(const nlohmann::json& j, const std::string& where,
                                            const RotationLookup& rotations) {
  const FieldTable& t = quaternion_path_fields();
  QuaternionPathElement e;
  e.rotation = RotationSpec::parse(require(j, "rotation", where), where + ".rotation", rotations);
  e.pole = t.expression(j, "pole", where);
  e.center = t.expression(j, "center", where);
  e.radius = t.expression(j, "radius", where);
  e.from = t.expression(j, "from", where);
  e.to = t.expression(j, "to", where);
  e.samples = t.expression(j, "samples", where);
  e.thickness = t.expression(j, "thickness", where);
  e.color = t.color(j, "color", where);
  e.antipode_color = t.color(j, "antipode_color", where);
  t.texts(j, "labels", e.labels, where);
  return e;
}

void expand_quaternion_path(const QuaternionPathElement& e, const Variables& vars, int samples,
                            const QuaternionAt& q_at, std::vector<Primitive>& out) {
  const Picture pic = picture_of(e, vars);
  const Span span = span_of(e, vars);
  const double r = e.thickness.scalar(vars);
  if (!(r > 0)) throw SceneError("quaternion_path thickness must be > 0");

  // −q's path is thinner: past 2π the two paths run over the same points, and q's then covers
  // −q's instead of fighting it for the depth.
  Tube path{{}, r, e.color, false}, antipode{{}, 0.6 * r, e.antipode_color, false};
  const int n = span.to != span.from ? samples : 1;
  for (int i = 0; i < n; ++i) {
    const double tau = n > 1 ? span.from + (span.to - span.from) * i / (n - 1) : span.from;
    const so3::Quaternion q = q_at(tau);
    // q and −q are equally near the pole only when both are on the great sphere q ⊥ P.
    const double d = std::min(pic.chart.distance_to_pole(q), pic.chart.distance_to_pole(negate(q)));
    if (d < kMinPoleDistance) {
      std::ostringstream msg;
      msg << "the quaternion path passes within " << d << " of the projection pole (0, n) at τ = "
          << tau << " (at least " << kMinPoleDistance
          << " is needed to keep it in the picture): choose a pole farther from the rotation axis";
      throw SceneError(msg.str());
    }
    path.points.push_back(pic.at(q));
    antipode.points.push_back(pic.at(negate(q)));
  }
  const Eigen::Vector3d q_end = path.points.back(), antipode_end = antipode.points.back();
  if (n > 1) {
    out.push_back(std::move(path));
    out.push_back(std::move(antipode));
  }
  out.push_back(Sphere{q_end, 3.5 * r, e.color, false});
  out.push_back(Sphere{antipode_end, 3.5 * r, e.antipode_color, false});
}

std::vector<Label> quaternion_path_labels(const QuaternionPathElement& e, const Variables& vars,
                                          const ParameterSet& params, const QuaternionAt& q_at) {
  const Picture pic = picture_of(e, vars);
  const so3::Quaternion q = q_at(span_of(e, vars).to);
  const double marker = 3.5 * e.thickness.scalar(vars);
  std::vector<Label> out;
  auto label = [&](const TextTemplate& text, const so3::Quaternion& at, const Color& color) {
    if (text.empty()) return;
    const Eigen::Vector3d p = pic.at(at), d = p - pic.center;
    const Eigen::Vector3d away = d.norm() > 0 ? d.normalized() : Eigen::Vector3d::UnitZ();
    out.push_back({p + marker * away, away, text.format(vars, params), color});
  };
  label(e.labels[0], q, e.color);
  label(e.labels[1], negate(q), e.antipode_color);
  return out;
}

}  // namespace rotviz::scene
