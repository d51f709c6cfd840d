#include "scene/sphere_grid.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace rotviz::scene {
namespace {

constexpr int kMaxGridLines = 64;
constexpr int kCircleSamples = 144;  // 2.5° a sample: smooth at 4K for a unit sphere

int count(const Expression& e, const Variables& vars, const char* what) {
  const double n = std::round(e.scalar(vars));
  if (!(n >= 0 && n <= kMaxGridLines)) {
    throw SceneError(std::string(what) + " must lie in [0, " + std::to_string(kMaxGridLines) + "]");
  }
  return static_cast<int>(n);
}

}  // namespace

SphereGridElement parse_sphere_grid(const nlohmann::json& j, const std::string& where) {
  check_keys(j, where,
             {"type", "visible", "center", "radius", "latitudes", "longitudes", "line_radius",
              "color", "equator_color", "pole_color"});
  SphereGridElement g;
  g.center = expression_or(j, "center", "[0, 0, 0]", where);
  g.radius = expression_or(j, "radius", "1", where);
  g.latitudes = expression_or(j, "latitudes", "5", where);
  g.longitudes = expression_or(j, "longitudes", "12", where);
  g.line_radius = expression_or(j, "line_radius", "0.006", where);
  auto color = [&](const char* key, const char* fallback) {
    return j.contains(key) ? parse_color_field(j[key], where + "." + key) : parse_color(fallback);
  };
  g.color = color("color", "neutral");
  g.equator_color = color("equator_color", "axis");
  g.pole_color = color("pole_color", "axis");
  return g;
}

void expand_sphere_grid(const SphereGridElement& g, const Variables& vars,
                        std::vector<Primitive>& out) {
  const Eigen::Vector3d c = g.center.vector(vars);
  const double r = g.radius.scalar(vars);
  const double line = g.line_radius.scalar(vars);
  if (!(r > 0) || !(line > 0)) throw SceneError("sphere_grid radius and line_radius must be > 0");
  const int latitudes = count(g.latitudes, vars, "latitudes");
  const int longitudes = count(g.longitudes, vars, "longitudes");
  // Latitude k: the circle at polar angle θ = kπ/(n+1) from +z.
  for (int k = 1; k <= latitudes; ++k) {
    const double theta = M_PI * k / (latitudes + 1);
    const bool equator = 2 * k == latitudes + 1;
    Tube t{{}, equator ? 1.8 * line : line, equator ? g.equator_color : g.color, true};
    for (int i = 0; i <= kCircleSamples; ++i) {
      const double phi = 2 * M_PI * i / kCircleSamples;
      t.points.push_back(c + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                 std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
    out.push_back(std::move(t));
  }
  // Longitude k: the half great circle at azimuth φ = 2πk/n from pole to pole.
  for (int k = 0; k < longitudes; ++k) {
    const double phi = 2 * M_PI * k / longitudes;
    Tube t{{}, line, g.color, true};
    for (int i = 0; i <= kCircleSamples / 2; ++i) {
      const double theta = M_PI * i / (kCircleSamples / 2);
      t.points.push_back(c + r * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                 std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
    out.push_back(std::move(t));
  }
  for (double z : {1.0, -1.0})
    out.push_back(Sphere{c + Eigen::Vector3d(0, 0, z * r), 4 * line, g.pole_color, false});
}

}  // namespace rotviz::scene
