#pragma once
// A chart of the sphere S²: latitude and longitude circles (the lecture's "local coordinate
// charts (latitude and longitude)"), the equator emphasised and the poles marked, drawn as
// curves that follow the hidden-line convention behind an occluding sphere.
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace rotviz::scene {

struct SphereGridElement {
  Expression center = Expression::constant(Eigen::Vector3d::Zero());
  Expression radius = Expression::constant(1.0);
  Expression pole = Expression::constant(Eigen::Vector3d::UnitZ());  // the chart's polar axis
  Expression theta0 = Expression::constant(0.0);  // polar-angle range of the chart
  Expression theta1 = Expression::parse("pi");
  Expression latitudes = Expression::constant(5);    // circles between the poles, equator included
  Expression longitudes = Expression::constant(12);  // half great circles from pole to pole
  Expression line_radius = Expression::constant(0.006);
  Color color;          // grid lines
  Color equator_color;  // the equator, drawn thicker
  Color pole_color;     // ball markers at the poles
};

/// Reads {"type": "sphere_grid", "center", "radius", "pole", "theta": [θ0, θ1], "latitudes",
/// "longitudes", "line_radius", "color", "equator_color", "pole_color"}. Precondition: `j`
/// passed sphere_grid_fields().check; throws SceneError for a malformed expression or text.
SphereGridElement parse_sphere_grid(const nlohmann::json& j, const std::string& where);
/// The sphere_grid element's fields (table "sphere_grid").
const FieldTable& sphere_grid_fields();

/// Polar angles θ are measured from `pole`. Over the whole sphere (θ in [0, π]) the latitude
/// circles are at θ = k·π/(latitudes + 1); over a chart's band [θ0, θ1] they run from the one
/// boundary to the other, θ = θ0 + (θ1 − θ0)·k/(latitudes − 1). Longitudes at azimuths
/// k·2π/longitudes span the band. Each is a show_hidden Tube; the poles ±pole (the chart's
/// singular points) are marked with two Spheres.
/// Throws SceneError for counts outside [0, 64] or a radius that is not positive.
void expand_sphere_grid(const SphereGridElement& g, const Variables& vars,
                        std::vector<Primitive>& out);

}  // namespace rotviz::scene
