#pragma once
// The `gimbal` element: a three-ring mechanism that realises an Euler sequence, the lecture's
// "Composition of Three Rotations" R = R_1(a) R_2(b) R_3(c) made of metal. The outer ring turns
// about the first axis, fixed in the world; the middle ring about the second, carried by the
// outer ring; the inner ring about the third, carried by the middle ring; the body (a frame
// triad and an asymmetric aircraft) is fixed in the inner ring. Near the singular middle angle
// (lecture: "theta = 0 is a special (singular) case") the first and third axles come into line
// and their rings blend towards the warning colour.
//
// JSON (docs/gimbals.md, docs/scene-format.md):
//   {"type": "gimbal", "sequence": "ZYZ" | "$name", "angles": [a, b, c]}
//   {"type": "gimbal", "sequence": ..., "rotation": R, "branch": "canonical" | "alternate"}
// optional: "origin", "scale", "frame" (0/1), "aircraft" (0/1), "highlight" (0/1),
// "opacity", "family" (copies per side at a singular configuration), "spread", "slide".
// Inside "angles" the names `singular` (the sequence's singular middle angle: 0 for proper,
// pi/2 for Tait-Bryan sequences) and `away` (+1 proper, -1 Tait-Bryan: the direction from the
// singular value into the canonical range) are defined, so `singular + away * d` is the middle
// angle at distance d from the singularity for every sequence.
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/parameter.hpp"
#include "scene/rotation_spec.hpp"
#include "scene/scene.hpp"
#include "so3/euler.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rotviz::scene {

struct GimbalElement {
  std::string sequence = "ZYZ";          ///< a sequence string, or "$name" of a choice
  std::vector<Expression> angles;        ///< three, in letter order; empty with `rotation`
  std::optional<RotationSpec> rotation;  ///< the body orientation, instead of angles
  bool alternate = false;                ///< with `rotation`: the sigma = -1 branch
  Expression origin = Expression::constant(Eigen::Vector3d::Zero());
  Expression scale = Expression::constant(1.0);
  Expression frame = Expression::constant(1.0);     ///< draw the body frame triad (0/1)
  Expression aircraft = Expression::constant(1.0);  ///< draw the body aircraft (0/1)
  Expression highlight = Expression::constant(1.0);
  Expression opacity = Expression::constant(1.0);
  /// Faint copies of the mechanism per side at a singular configuration (0..12), their first
  /// angles up to +-spread from the main one; ignored when not singular.
  Expression family = Expression::constant(0.0);
  Expression spread = Expression::parse("120 * deg");
  /// At a singular configuration: moves the drawn gimbal along the family by this change of the
  /// first angle (the third compensates); ignored elsewhere, where no family exists.
  Expression slide = Expression::constant(0.0);
  /// Name each ring at its mark with its Euler angle (φ, θ, ψ in the sequence's letter order)
  /// and the body triad's tips x′, y′, z′ (0/1).
  Expression labels = Expression::constant(1.0);
};

/// Reads the JSON form above. Precondition: `j` passed gimbal_fields().check (keys, types, one
/// of "angles" and "rotation", "branch" only with "rotation"). A sequence string that names no
/// Euler sequence is a SceneError naming `where`.
GimbalElement parse_gimbal(const nlohmann::json& j, const std::string& where,
                           const RotationLookup& rotations = {});
/// The gimbal element's fields (table "gimbal").
const FieldTable& gimbal_fields();

/// The labels of the main mechanism (see `labels`); none when `labels` is 0.
std::vector<Label> gimbal_labels(const GimbalElement& g, const Variables& vars,
                                 const ParameterSet& params);

/// Sizes of the mechanism at scale 1 (multiplied by the element's scale).
struct GimbalDimensions {
  static constexpr double outer_radius = 1.56;
  static constexpr double middle_radius = 1.28;
  static constexpr double inner_radius = 1.0;
  static constexpr double ring_thickness = 0.05;
  static constexpr double axle_radius = 0.017;
  static constexpr double axle_overhang = 0.34;   ///< outer axle beyond the outer ring
  static constexpr double bearing_radius = 0.05;  ///< the fixed stand at the outer axle's ends
  static constexpr double mark_radius = 0.075;    ///< the ball on each ring that shows its turn
  static constexpr double frame_length = 0.82;    ///< body triad arrows
  static constexpr double aircraft_size = 1.2;    ///< aircraft scale (nose to tail ~1.15)
};

/// The mechanism drawn for a sequence: the intrinsic sequence whose rings are nested in letter
/// order, and its angles. Intrinsic sequences are their own mechanism. An extrinsic "abc" with
/// angles (alpha, beta, gamma) is R = R_c(gamma) R_b(beta) R_a(alpha) (design.md), which is the
/// intrinsic "CBA" with angles (gamma, beta, alpha): the letters reversed.
struct GimbalPose {
  so3::Sequence mechanism;  ///< always intrinsic
  Eigen::Vector3d angles;   ///< of the mechanism, outer to inner
  /// Model transforms (ring -> world) of the outer, middle and inner ring: T1 = R_1(a),
  /// T2 = T1 R_2(b), T3 = T2 R_3(c) = R, the body's orientation.
  std::array<Eigen::Matrix3d, 3> rings;

  /// World direction of ring n's axle: T_n e_{axis n} (outer: fixed e_1).
  Eigen::Vector3d axle(int n) const;
  /// Normal of ring n's plane. A ring contains its own axle and the bearings of the next axle:
  /// outer T1 (e_1 x e_2), middle T2 (e_2 x e_3), inner T3 e_2 (perpendicular to e_3).
  Eigen::Vector3d ring_normal(int n) const;
  /// Unit direction from the centre to ring n's mark: 45° from its axle in the ring's plane,
  /// T_n (e_axle + n_local x e_axle) / sqrt 2. A ring turned by pi about its axle lies in the
  /// same place, and only the mark shows it (the two branches differ exactly so).
  Eigen::Vector3d mark(int n) const;
};

/// The pose of the mechanism for `seq` at `angles` (letter order). Any finite angles.
GimbalPose gimbal_pose(const so3::Sequence& seq, const Eigen::Vector3d& angles);

/// One line saying which mechanism is drawn, e.g. "ZYZ: outer ring about z (fixed in the world),
/// middle about y, inner about z" or, for "xyz", "xyz (a, b, c) is drawn as the intrinsic ZYX
/// with angles (c, b, a): outer ring about z ...". For the scene description and, later, text.
std::string mechanism_description(const so3::Sequence& seq);

/// Angle between the lines of the first and third axles, in [0, pi/2]:
/// atan2(|u1 x u3|, |u1 . u3|), accurate near 0. It equals the middle angle's distance to its
/// singular value: min(b, pi - b) (proper) or pi/2 - |b| (Tait-Bryan).
double merge_angle(const GimbalPose& pose);

/// Below this merge angle the highlight is complete (the so3 singularity tolerance).
inline constexpr double kMergeTolerance = so3::kDefaultSingularityTolerance;
/// Above this merge angle there is no highlight.
inline constexpr double kHighlightOnset = 60.0 * so3::kPi / 180.0;

/// Weight of the warning colour for a merge angle d: 1 for d <= kMergeTolerance, else
/// (1 - x)^2 with x = min(d / kHighlightOnset, 1): continuous, non-increasing in d, 0 from
/// kHighlightOnset on, and steepest near the singularity (30°: 0.25, 10°: 0.69, 1°: 0.97), so
/// the colour keeps changing all the way in.
double highlight_weight(double merge_angle);

/// (1 - w) a + w b channel by channel (alpha too), w clamped to [0, 1]; exactly b at w = 1.
Color blend(const Color& a, const Color& b, double w);

/// The primitives of one gimbal element, appended to `out`, in this order: for each copy of the
/// singular family (none unless `family` > 0 and the pose is singular) its outer and middle
/// axle and ring; then the mechanism: outer axle, its two bearings, outer ring, middle axle,
/// middle ring, inner axle, inner ring; then the body: the triad's x, y, z arrows (the only
/// Arrows) and the aircraft (Segments and Spheres). Throws SceneError for a bad sequence or a
/// failing expression.
void expand_gimbal(const GimbalElement& g, const Variables& vars, const ParameterSet& params,
                   std::vector<Primitive>& out);

/// The angles (letter order) of the main gimbal and of every family copy of `g` at these
/// variables, main first; the copies are empty unless the configuration is singular.
std::vector<Eigen::Vector3d> gimbal_angles(const GimbalElement& g, const Variables& vars,
                                           const ParameterSet& params);

}  // namespace rotviz::scene
