#pragma once
// The orbit of a point under rotation at constant angular velocity, the lecture's
// p(t) = exp(ω̂ t) p(0): a circle about the axis ω, with arrowheads for the direction of motion,
// tick marks at equal time steps (equal angles, as the velocity is constant), and p and R p
// marked. The curve follows the hidden-line convention behind an occluding sphere.
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/parameter.hpp"
#include "scene/scene.hpp"
#include "scene/text_template.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>
#include <vector>

namespace rotviz::scene {

struct OrbitElement {
  Expression axis = Expression::constant(Eigen::Vector3d::UnitZ());  // ω's direction, non-zero
  Expression angle = Expression::parse("2 * pi");  // |ω| Δt: the angle turned at τ = 1
  Expression point = Expression::constant(Eigen::Vector3d::UnitX());  // p = p(0)
  Expression from = Expression::constant(0.0);  // drawn for τ in [from, to] ⊂ [0, 1]
  Expression to = Expression::parse("t");
  Expression samples = Expression::constant(128);
  Expression ticks = Expression::constant(12);  // marks at τ = k / ticks
  Expression arrows = Expression::constant(2);  // arrowheads along the drawn part
  Expression radius = Expression::constant(0.012);
  Color color;
  Color marker_color;  // p; R p takes the curve's colour
  std::vector<TextTemplate> labels = std::vector<TextTemplate>(2);  // beside p and R p, e.g. "p(0)" and "p(t)"
};

/// Reads {"type": "orbit", "axis", "angle", "point", "from", "to", "samples", "ticks",
/// "arrows", "radius", "color", "marker_color", "labels"}. Precondition: `j`
/// passed orbit_fields().check; throws SceneError for a malformed expression or text.
OrbitElement parse_orbit(const nlohmann::json& j, const std::string& where);
/// The orbit element's fields (table "orbit").
const FieldTable& orbit_fields();

/// p(τ) = exp(ω̂ · angle · τ) p with ω̂ = hat(normalize(axis)) (so3::rot, Rodrigues). Emits the
/// curve (a show_hidden Tube), the ticks and the p, R p markers (Spheres), the arrowheads
/// (Arrows that are all head). Throws SceneError for a zero axis or bad counts.
void expand_orbit(const OrbitElement& o, const Variables& vars, std::vector<Primitive>& out);

/// The labels of p and R p (those given in "labels"), beside their markers.
std::vector<Label> orbit_labels(const OrbitElement& o, const Variables& vars,
                                const ParameterSet& params);

}  // namespace rotviz::scene
