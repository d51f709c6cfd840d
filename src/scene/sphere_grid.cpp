#include "scene/sphere_grid.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace rotviz::scene {
namespace {

constexpr int kCircleSamples = 144;  // 2.5° a sample: smooth at 4K for a unit sphere

}  // namespace

const FieldTable& sphere_grid_fields() {
  static const FieldTable t{
      "sphere_grid",
      "latitude and longitude lines of a sphere about a pole, over the polar band theta",
      {element_type_field("sphere_grid"), element_visible_field(),
       Field("center", FieldKind::vector, "the sphere's centre").defaults("[0, 0, 0]"),
       Field("radius", FieldKind::scalar, "the sphere's radius").defaults("1"),
       Field("pole", FieldKind::vector, "the chart's polar axis").defaults("[0, 0, 1]"),
       Field("theta", FieldKind::scalars, "[θ0, θ1], the polar-angle range, 0 ≤ θ0 < θ1 ≤ π")
           .sized(2)
           .defaults("[0, \"pi\"]"),
       Field("latitudes", FieldKind::scalar, "circles between the poles, equator included")
           .defaults("5")
           .between(0, kMaxGridLines),
       Field("longitudes", FieldKind::scalar, "half great circles from pole to pole")
           .defaults("12")
           .between(0, kMaxGridLines),
       Field("line_radius", FieldKind::scalar, "the lines' tube radius").defaults("0.006"),
       Field("color", FieldKind::color, "the lines").defaults("neutral"),
       Field("equator_color", FieldKind::color, "the equator, drawn thicker").defaults("axis"),
       Field("pole_color", FieldKind::color, "the ball markers at the poles").defaults("axis")}};
  return t;
}

SphereGridElement parse_sphere_grid(const nlohmann::json& j, const std::string& where) {
  const FieldTable& t = sphere_grid_fields();
  SphereGridElement g;
  g.center = t.expression(j, "center", where);
  g.radius = t.expression(j, "radius", where);
  g.pole = t.expression(j, "pole", where);
  const std::vector<Expression> range = t.expressions(j, "theta", where);
  g.theta0 = range[0];
  g.theta1 = range[1];
  g.latitudes = t.expression(j, "latitudes", where);
  g.longitudes = t.expression(j, "longitudes", where);
  g.line_radius = t.expression(j, "line_radius", where);
  g.color = t.color(j, "color", where);
  g.equator_color = t.color(j, "equator_color", where);
  g.pole_color = t.color(j, "pole_color", where);
  return g;
}

void expand_sphere_grid(const SphereGridElement& g, const Variables& vars,
                        std::vector<Primitive>& out) {
  const Eigen::Vector3d c = g.center.vector(vars);
  const double r = g.radius.scalar(vars);
  const double line = g.line_radius.scalar(vars);
  if (!(r > 0) || !(line > 0)) throw SceneError("sphere_grid radius and line_radius must be > 0");
  const int latitudes = g.latitudes.count(vars, "latitudes", 0, kMaxGridLines);
  const int longitudes = g.longitudes.count(vars, "longitudes", 0, kMaxGridLines);
  const Eigen::Vector3d pole = g.pole.vector(vars);
  if (!(pole.norm() > 0)) throw SceneError("sphere_grid pole is zero");
  const double t0 = g.theta0.scalar(vars), t1 = g.theta1.scalar(vars);
  if (!(0 <= t0 && t0 < t1 && t1 <= M_PI)) {
    throw SceneError("sphere_grid theta must satisfy 0 <= theta0 < theta1 <= pi");
  }
  // The chart's frame: e3 along the pole, e1 and e2 spanning its equator plane.
  const Eigen::Vector3d e3 = pole.normalized();
  // e1: the world x axis made orthogonal to the pole (so a z-pole chart has azimuth 0 at +x),
  // or the world y axis when the pole is along x.
  const Eigen::Vector3d ref =
      std::abs(e3.x()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = (ref - ref.dot(e3) * e3).normalized();
  const Eigen::Vector3d e2 = e3.cross(e1);
  auto at = [&](double theta, double phi) -> Eigen::Vector3d {
    return c +
           r * (std::sin(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2) + std::cos(theta) * e3);
  };
  const bool whole = t0 == 0.0 && t1 == M_PI;
  for (int k = 0; k < latitudes; ++k) {
    const double theta =
        whole ? M_PI * (k + 1) / (latitudes + 1) : t0 + (t1 - t0) * k / std::max(1, latitudes - 1);
    const bool equator = std::abs(theta - M_PI / 2) < 1e-9;
    Tube t{{}, equator ? 1.8 * line : line, equator ? g.equator_color : g.color, true};
    for (int i = 0; i <= kCircleSamples; ++i) {
      t.points.push_back(at(theta, 2 * M_PI * i / kCircleSamples));
    }
    out.push_back(std::move(t));
  }
  // Longitude k: at azimuth φ = 2πk/n, across the band (pole to pole over the whole sphere).
  const int steps = std::max(2, static_cast<int>(std::ceil(kCircleSamples / 2 * (t1 - t0) / M_PI)));
  for (int k = 0; k < longitudes; ++k) {
    const double phi = 2 * M_PI * k / longitudes;
    Tube t{{}, line, g.color, true};
    for (int i = 0; i <= steps; ++i) t.points.push_back(at(t0 + (t1 - t0) * i / steps, phi));
    out.push_back(std::move(t));
  }
  for (double side : {1.0, -1.0}) {
    out.push_back(Sphere{c + side * r * e3, 4 * line, g.pole_color, false});
  }
}

}  // namespace rotviz::scene
