#pragma once
// The double cover of SO(3) by the unit quaternions S³, drawn: the path q(τ) of a rotation's unit
// quaternion, taken continuously (no canonical sign), and its antipode −q(τ), which gives the same
// rotation matrix, both seen in R³ through the stereographic projection of S³ from a pole.
// A rotation through 2π takes q from 1 to −1, halfway round its great circle; only 4π brings it
// back (lecture, "Unit Quaternion": q and −q represent the same rotation).
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/parameter.hpp"
#include "scene/rotation_spec.hpp"
#include "scene/scene.hpp"
#include "scene/text_template.hpp"
#include "so3/quaternion.hpp"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <string>
#include <vector>

namespace rotviz::scene {

struct QuaternionPathElement {
  RotationSpec rotation;  // q(τ) = rotation.quaternion() at time τ: rotvec, axis_angle, quat
  // n: projected from (0, n); meant to stay fixed (the picture's basis jumps by 90° where two
  // of n's components cross in size)
  Expression pole = Expression::constant(Eigen::Vector3d::UnitX());
  Expression center = Expression::constant(Eigen::Vector3d::Zero());  // the picture's origin
  Expression radius = Expression::constant(1.0);  // the image of the great sphere q ⊥ (0, n)
  Expression from = Expression::constant(0.0);    // drawn for τ in [from, to]
  Expression to = Expression::parse("t");
  Expression samples = Expression::constant(256);
  Expression thickness = Expression::constant(0.014);  // the curves' tube radius
  Color color;           // q
  Color antipode_color;  // −q
  std::vector<TextTemplate> labels = std::vector<TextTemplate>(2);  // beside q and −q
};

/// Reads {"type": "quaternion_path", "rotation", "pole", "center", "radius", "from", "to",
/// "samples", "thickness", "color", "antipode_color", "labels"}. Precondition: `j`
/// passed quaternion_path_fields().check; throws SceneError for a malformed expression or text.
QuaternionPathElement parse_quaternion_path(const nlohmann::json& j, const std::string& where,
                                            const RotationLookup& rotations = {});
/// The quaternion_path element's fields (table "quaternion_path").
const FieldTable& quaternion_path_fields();

/// Stereographic projection of S³ from the pole P = (0, n), |n| = 1, onto the 3-space P⊥:
///   σ(q) = (q·E₁, q·E₂, q·E₃) / (1 − q·P),
/// in the orthonormal basis E₁ = 1 (the picture's x), E₂ = (0, e₂), E₃ = (0, n × e₂) of P⊥, where
/// e₂ is the unit vector of the coordinate axis least aligned with n, made perpendicular to n
/// (n = i gives the picture axes 1, j, k). Great spheres through ±1 map to spheres or planes
/// through σ(±1) = ±E₁, great circles to circles; the great sphere q ⊥ P maps to the unit sphere.
/// Source: A. J. Hanson, "Visualizing Quaternions", Morgan Kaufmann 2006, ch. 20 (projection of
/// S³). Precondition: |n| = 1, |q| = 1, q ≠ P.
class StereographicChart {
 public:
  explicit StereographicChart(const Eigen::Vector3d& n);
  Eigen::Vector3d project(const so3::Quaternion& q) const;
  /// 1 − q·P: σ(q) grows as this falls to 0 at the pole (|σ(q)|² = (1 + q·P) / (1 − q·P)).
  double distance_to_pole(const so3::Quaternion& q) const;

 private:
  Eigen::Vector3d n_, e2_, e3_;
};

/// Below this 1 − q·P the path is too near the pole to draw (|σ(q)| > 6.2 radii): SceneError.
inline constexpr double kMinPoleDistance = 0.05;

/// The unit quaternion of the element's rotation at time τ (the caller evaluates the scene's
/// expressions at τ).
using QuaternionAt = std::function<so3::Quaternion(double tau)>;

/// Emits the curves σ(q(τ)) and σ(−q(τ)) at `samples` times τ evenly in [from, to] (Tubes,
/// −q's 0.6 times as thick; the caller has counted `samples` from the element and charged the
/// work), and markers at their ends (Spheres), placed at center + radius · σ. Throws SceneError
/// for a pole of zero length, a radius or thickness that is not positive, or a sample within
/// kMinPoleDistance of the pole (between samples the path is not checked: sample it finely).
void expand_quaternion_path(const QuaternionPathElement& e, const Variables& vars, int samples,
                            const QuaternionAt& q_at, std::vector<Primitive>& out);

/// The labels beside the markers of q(to) and −q(to), pointing away from the picture's origin.
std::vector<Label> quaternion_path_labels(const QuaternionPathElement& e, const Variables& vars,
                                          const ParameterSet& params, const QuaternionAt& q_at);

}  // namespace rotviz::scene
