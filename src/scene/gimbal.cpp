#include "scene/gimbal.hpp"

#include "scene/frame_style.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "so3/error.hpp"
#include "so3/so3.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace rotviz::scene {
namespace {

using D = GimbalDimensions;

/// Alpha of a family copy, relative to the element's opacity: faint, so the main gimbal reads
/// first.
constexpr double kFamilyAlpha = 0.22;
/// Darkening of an axle relative to its ring, so the axle reads as a separate part.
constexpr double kAxleDarkening = 0.35;

const char* const kAxisColor[3] = {"x", "y", "z"};
const char* const kAxisLetter[3] = {"x", "y", "z"};


// The angles of the element, before any family slide.
Eigen::Vector3d base_angles(const GimbalElement& g, const so3::Sequence& seq, const Variables& vars,
                            const ParameterSet& params) {
  if (g.rotation) {
    const Eigen::Matrix3d r = g.rotation->evaluate(vars, params);
    const so3::EulerSolution sol = so3::matrix_to_euler(r, seq);
    if (!g.alternate) return sol.canonical;
    if (!sol.alternate) {
      throw SceneError("branch: the rotation is singular for " + seq.name() +
                       " (a one-parameter family, no alternate branch)");
    }
    return *sol.alternate;
  }
  const Variables v = euler_variables(vars, seq);
  return {g.angles[0].scalar(v), g.angles[1].scalar(v), g.angles[2].scalar(v)};
}

// The angles moved along the singular family by `delta` on the first angle: the middle angle at
// its singular value, first' = first + delta and the third from first' +- third' = value.
Eigen::Vector3d along_family(const so3::EulerSolution& sol, const Eigen::Vector3d& angles,
                             double delta) {
  const double first = angles[0] + delta;
  const double third = sol.family->combination == so3::Combination::FirstPlusThird
                           ? sol.family->value - first
                           : first - sol.family->value;
  return {first, sol.canonical[1], third};
}

Color with_alpha(Color c, double alpha) {
  c.a = static_cast<float>(c.a * alpha);
  return c;
}

// Adds the outer/middle/inner ring n (0, 1, 2) and its axle.
struct Painter {
  const GimbalPose& pose;
  Eigen::Vector3d origin;
  double scale;
  double weight;  // highlight weight of the first and third rings
  double alpha;
  std::vector<Primitive>& out;

  Color ring_color(int n) const {
    const Color base = parse_color(kAxisColor[pose.mechanism.axes[n]]);
    const Color c = n == 1 ? base : blend(base, parse_color("warning"), weight);
    return with_alpha(c, alpha);
  }
  Color axle_color(int n) const {
    const Color ring = ring_color(n);
    return blend(ring, Color{0, 0, 0, ring.a}, kAxleDarkening);
  }
  // Axle of ring n: through the centre, reaching the ring that carries it (the world stand for
  // the outer ring).
  void axle(int n) const {
    const double reach = n == 0   ? D::outer_radius + D::axle_overhang
                         : n == 1 ? D::outer_radius
                                  : D::middle_radius;
    const Eigen::Vector3d u = pose.axle(n);
    out.push_back(Segment{origin - scale * reach * u, origin + scale * reach * u,
                          scale * D::axle_radius, axle_color(n)});
  }
  void ring(int n) const {
    const double radius = n == 0 ? D::outer_radius : n == 1 ? D::middle_radius : D::inner_radius;
    out.push_back(Ring{origin, pose.ring_normal(n), scale * radius, scale * D::ring_thickness,
                       ring_color(n)});
    out.push_back(
        Sphere{origin + scale * radius * pose.mark(n), scale * D::mark_radius, axle_color(n)});
  }
  void bearings() const {
    const Color c = with_alpha(parse_color("axis"), alpha);
    for (double side : {-1.0, 1.0}) {
      out.push_back(
          Sphere{origin + side * scale * (D::outer_radius + D::axle_overhang) * pose.axle(0),
                 scale * D::bearing_radius, c});
    }
  }
};

// A small aircraft in body coordinates (x forward, y left, z up), inside the inner ring: a
// fuselage with a rounded nose, swept wings, a tailplane and a fin on top, so nose/tail,
// up/down and left/right are all unambiguous.
void add_aircraft(const Eigen::Matrix3d& r, const Eigen::Vector3d& origin, double s, double alpha,
                  std::vector<Primitive>& out) {
  const Color hull = with_alpha(parse_color("#b8bcc4"), alpha);
  const Color fin = with_alpha(parse_color("#6f7580"), alpha);
  auto at = [&](double x, double y, double z) {
    return Eigen::Vector3d(origin + s * (r * Eigen::Vector3d(x, y, z)));
  };
  out.push_back(Segment{at(-0.52, 0, 0), at(0.44, 0, 0), s * 0.07, hull});
  out.push_back(Sphere{at(0.44, 0, 0), s * 0.07, hull});
  for (double side : {-1.0, 1.0}) {
    out.push_back(Segment{at(0.12, 0, 0), at(-0.1, side * 0.56, 0), s * 0.032, hull});
    out.push_back(Segment{at(-0.42, 0, 0), at(-0.52, side * 0.22, 0), s * 0.024, hull});
  }
  out.push_back(Segment{at(-0.36, 0, 0.02), at(-0.52, 0, 0.26), s * 0.026, fin});
}

}  // namespace

const FieldTable& gimbal_fields() {
  static const FieldTable t = [] {
    FieldTable g{
        "gimbal",
        "three rings realising an Euler sequence, with a body frame and an aircraft in the inner "
        "ring; its singular configurations are highlighted",
        {element_type_field("gimbal"), element_visible_field(),
         Field("sequence", FieldKind::sequence, "the Euler sequence the rings realise").needed(),
         Field("angles", FieldKind::scalars,
               "the three angles in letter order (may use `singular` and `away`)")
             .sized(3),
         Field("rotation", FieldKind::rotation, "the body orientation, instead of angles"),
         Field("branch", FieldKind::word, "with rotation: the σ = +1 or σ = −1 angles")
             .one_of({"canonical", "alternate"})
             .defaults("canonical"),
         Field("origin", FieldKind::vector, "the mechanism's centre").defaults("[0, 0, 0]"),
         Field("scale", FieldKind::scalar, "its size").defaults("1"),
         Field("frame", FieldKind::scalar, "draw the body frame triad (0/1)").defaults("1"),
         Field("aircraft", FieldKind::scalar, "draw the body aircraft (0/1)").defaults("1"),
         Field("highlight", FieldKind::scalar, "blend rings towards the warning colour near the "
                                                "singularity (0/1)")
             .defaults("1"),
         Field("opacity", FieldKind::scalar, "the mechanism's opacity").defaults("1"),
         Field("family", FieldKind::scalar,
               "faint copies per side at a singular configuration")
             .defaults("0")
             .between(0, kMaxGimbalFamily),
         Field("spread", FieldKind::scalar, "the family's first angles reach ± this")
             .defaults("120 * deg"),
         Field("slide", FieldKind::scalar,
               "at a singular configuration: move along the family by this change of the first "
               "angle")
             .defaults("0"),
         Field("labels", FieldKind::scalar, "name the rings' angles and the body triad (0/1)")
             .defaults("1")}};
    g.exclusive = {"angles", "rotation"};
    g.exclusive_required = true;
    g.dependent = {{"branch", "rotation"}};
    return g;
  }();
  return t;
}

GimbalElement parse_gimbal(const nlohmann::json& j, const std::string& where,
                           const RotationLookup& rotations) {
  const FieldTable& t = gimbal_fields();
  GimbalElement g;
  g.sequence = t.string(j, "sequence");
  if (g.sequence.empty() || g.sequence[0] != '$') {
    try {
      so3::parse_sequence(g.sequence);
    } catch (const so3::InputError& e) {
      throw SceneError(where + ".sequence: " + e.what());
    }
  }
  if (j.contains("angles")) g.angles = t.expressions(j, "angles", where);
  if (j.contains("rotation")) {
    g.rotation = RotationSpec::parse(j["rotation"], where + ".rotation", rotations);
  }
  g.alternate = t.string(j, "branch") == "alternate";
  g.origin = t.expression(j, "origin", where);
  g.scale = t.expression(j, "scale", where);
  g.frame = t.expression(j, "frame", where);
  g.aircraft = t.expression(j, "aircraft", where);
  g.highlight = t.expression(j, "highlight", where);
  g.opacity = t.expression(j, "opacity", where);
  g.family = t.expression(j, "family", where);
  g.spread = t.expression(j, "spread", where);
  g.slide = t.expression(j, "slide", where);
  g.labels = t.expression(j, "labels", where);
  return g;
}

Eigen::Vector3d GimbalPose::axle(int n) const {
  return rings[static_cast<std::size_t>(n)].col(mechanism.axes[static_cast<std::size_t>(n)]);
}

Eigen::Vector3d GimbalPose::ring_normal(int n) const {
  const auto& ax = mechanism.axes;
  if (n == 2) return rings[2].col(ax[1]);
  // The plane of ring n holds axle n and axle n + 1 (both in ring n's coordinates); its normal
  // is the remaining coordinate axis.
  const int m = 3 - ax[static_cast<std::size_t>(n)] - ax[static_cast<std::size_t>(n) + 1];
  return rings[static_cast<std::size_t>(n)].col(m);
}

Eigen::Vector3d GimbalPose::mark(int n) const {
  const Eigen::Matrix3d& t = rings[static_cast<std::size_t>(n)];
  const Eigen::Vector3d axle_local =
      Eigen::Vector3d::Unit(mechanism.axes[static_cast<std::size_t>(n)]);
  const Eigen::Vector3d normal_local = t.transpose() * ring_normal(n);
  return t * (axle_local + normal_local.cross(axle_local)) / std::sqrt(2.0);
}

GimbalPose gimbal_pose(const so3::Sequence& seq, const Eigen::Vector3d& angles) {
  GimbalPose p;
  p.mechanism = seq;
  p.angles = angles;
  if (!seq.intrinsic) {
    p.mechanism.intrinsic = true;
    p.mechanism.axes = {seq.axes[2], seq.axes[1], seq.axes[0]};
    p.angles = {angles[2], angles[1], angles[0]};
  }
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  for (std::size_t n = 0; n < 3; ++n) {
    t = so3::compose(t, so3::rot_axis(p.mechanism.axes[n], p.angles[static_cast<int>(n)]));
    p.rings[n] = t;
  }
  return p;
}

std::string mechanism_description(const so3::Sequence& seq) {
  const GimbalPose p = gimbal_pose(seq, Eigen::Vector3d::Zero());
  const auto& ax = p.mechanism.axes;
  std::string rings = "outer ring about " + std::string(kAxisLetter[ax[0]]) +
                      " (fixed in the world), middle about " + kAxisLetter[ax[1]] +
                      ", inner about " + kAxisLetter[ax[2]];
  if (seq.intrinsic) return seq.name() + ": " + rings;
  return seq.name() + " (a, b, c) is drawn as the intrinsic " + p.mechanism.name() +
         " with angles (c, b, a): " + rings;
}

double merge_angle(const GimbalPose& pose) {
  const Eigen::Vector3d u1 = pose.axle(0), u3 = pose.axle(2);
  return std::atan2(u1.cross(u3).norm(), std::abs(u1.dot(u3)));
}

double highlight_weight(double merge_angle) {
  if (merge_angle <= kMergeTolerance) return 1.0;
  const double x = std::min(merge_angle / kHighlightOnset, 1.0);
  return (1.0 - x) * (1.0 - x);
}

Color blend(const Color& a, const Color& b, double w) {
  const float v = static_cast<float>(std::clamp(w, 0.0, 1.0));
  if (v == 1.0f) return b;
  auto mix = [v](float p, float q) { return (1.0f - v) * p + v * q; };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

std::vector<Eigen::Vector3d> gimbal_angles(const GimbalElement& g, const Variables& vars,
                                           const ParameterSet& params) {
  const so3::Sequence seq = resolve_sequence(g.sequence, params);
  const Eigen::Vector3d angles = base_angles(g, seq, vars, params);
  const so3::EulerSolution sol = so3::matrix_to_euler(so3::euler_to_matrix(angles, seq), seq);
  if (!sol.singular) return {angles};
  const double slide = g.slide.scalar(vars);
  const Eigen::Vector3d main = slide == 0.0 ? angles : along_family(sol, angles, slide);
  std::vector<Eigen::Vector3d> all{main};
  const double n = std::round(g.family.scalar(vars));
  if (!(n >= 0 && n <= kMaxGimbalFamily)) {
    throw SceneError("family: expected 0 to " + std::to_string(kMaxGimbalFamily) +
                     " copies per side");
  }
  const double spread = g.spread.scalar(vars);
  for (int k = -static_cast<int>(n); k <= static_cast<int>(n); ++k) {
    if (k != 0) all.push_back(along_family(sol, angles, spread * k / n));
  }
  return all;
}

void expand_gimbal(const GimbalElement& g, const Variables& vars, const ParameterSet& params,
                   std::vector<Primitive>& out) {
  const so3::Sequence seq = resolve_sequence(g.sequence, params);
  const std::vector<Eigen::Vector3d> angles = gimbal_angles(g, vars, params);
  const Eigen::Vector3d origin = g.origin.vector(vars);
  const double s = g.scale.scalar(vars);
  const double opacity = std::clamp(g.opacity.scalar(vars), 0.0, 1.0);
  const bool highlight = g.highlight.scalar(vars) != 0.0;
  auto weight_of = [&](const GimbalPose& p) {
    return highlight ? highlight_weight(merge_angle(p)) : 0.0;
  };

  for (std::size_t k = 1; k < angles.size(); ++k) {
    const GimbalPose p = gimbal_pose(seq, angles[k]);
    const Painter copy{p, origin, s, weight_of(p), opacity * kFamilyAlpha, out};
    copy.axle(0);
    copy.ring(0);
    copy.axle(1);
    copy.ring(1);
  }

  const GimbalPose p = gimbal_pose(seq, angles[0]);
  const Painter main{p, origin, s, weight_of(p), opacity, out};
  main.axle(0);
  main.bearings();
  main.ring(0);
  main.axle(1);
  main.ring(1);
  main.axle(2);
  main.ring(2);

  const Eigen::Matrix3d& r = p.rings[2];
  if (g.frame.scalar(vars) != 0.0) {
    const double l = s * D::frame_length;
    for (int i = 0; i < 3; ++i) {
      out.push_back(Arrow{origin, l * r.col(i), l * kBodyStyle.radius, l * kBodyStyle.head_radius,
                          l * kBodyStyle.head_length,
                          with_alpha(parse_color(kBodyStyle.colors[i]), opacity)});
    }
  }
  if (g.aircraft.scalar(vars) != 0.0) add_aircraft(r, origin, s * D::aircraft_size, opacity, out);
}

std::vector<Label> gimbal_labels(const GimbalElement& g, const Variables& vars,
                                 const ParameterSet& params) {
  if (g.labels.scalar(vars) == 0.0) return {};
  const so3::Sequence seq = resolve_sequence(g.sequence, params);
  const GimbalPose p = gimbal_pose(seq, gimbal_angles(g, vars, params)[0]);
  const Eigen::Vector3d origin = g.origin.vector(vars);
  const double s = g.scale.scalar(vars);
  const double radii[3] = {D::outer_radius, D::middle_radius, D::inner_radius};
  // The mechanism's ring n turns through the sequence's angle n; an extrinsic sequence's
  // mechanism has the letters, and so the angles, reversed (see GimbalPose).
  const char* const names[3] = {"φ", "θ", "ψ"};
  std::vector<Label> out;
  for (int n = 0; n < 3; ++n) {
    const Eigen::Vector3d at = origin + s * (radii[n] + D::mark_radius) * p.mark(n);
    out.push_back({at, p.mark(n), names[seq.intrinsic ? n : 2 - n], parse_color("neutral")});
  }
  if (g.frame.scalar(vars) != 0.0) {
    const char* const axes[3] = {"x'", "y'", "z'"};
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d tip = origin + s * D::frame_length * p.rings[2].col(i);
      out.push_back({tip, p.rings[2].col(i), axes[i], parse_color(kBodyStyle.colors[i])});
    }
  }
  return out;
}

}  // namespace rotviz::scene
