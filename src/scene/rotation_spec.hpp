#pragma once
// A rotation written in a scene file, in any of the lecture's coordinate systems, with
// expressions for its numbers. The JSON keys are those of `rotviz convert`:
//   {"rotvec": V} | {"axis_angle": {"axis": V, "angle": S}} | {"quat": [w, x, y, z]}
//   | {"euler": {"seq": "ZYZ" or "$param", "angles": [a, b, c]}}  (see euler_variables) | {"matrix": [[..], [..], [..]]}
//   | {"compose": [R1, R2, ...]}  (R1 · R2 · …, i.e. R2 is applied first in world coordinates)
//   | {"slerp": {"from": R0, "to": R1, "t": S}}  (shortest-path spherical interpolation)
//   | {"track": NAME}  (the current value of the timeline's rotation track NAME)
//   | "identity" | NAME  (a rotation of the scene's "define", see definitions.hpp)
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/parameter.hpp"
#include "so3/euler.hpp"
#include "so3/quaternion.hpp"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rotviz::scene {

struct RotationSpec;
/// The defined rotation `name` (definitions.hpp); throws SceneError naming `where` when there is
/// none.
using RotationLookup = std::function<std::shared_ptr<const RotationSpec>(
    const std::string& name, const std::string& where)>;

struct RotationSpec {
  enum class Kind { identity, rotvec, axis_angle, quat, euler, matrix, compose, slerp, track, named };
  Kind kind = Kind::identity;
  std::vector<Expression> numbers;  // rotvec: 1 vector; axis_angle: axis, angle; quat: 4; euler: 3;
                                    // matrix: 9 (row-major)
  std::string sequence;             // euler: "ZYZ", or "$name" of a choice parameter
  std::vector<RotationSpec> factors;  // compose; slerp: from, to (and numbers[0] is t)
  std::string track;                  // track: the rotation track's name; named: the name
  std::shared_ptr<const RotationSpec> definition;  // named: the defined rotation
  std::size_t definition_size = 0;  // named: definition->size(), counted once when parsed

  /// Reads the JSON form above; `where` names the place in the file for error messages. A name
  /// is looked up with `rotations`; without it a name is an error.
  static RotationSpec parse(const nlohmann::json& j, const std::string& where,
                            const RotationLookup& rotations = {});
  /// The rotation matrix R (body → world). Throws SceneError with `where` context.
  Eigen::Matrix3d evaluate(const Variables& vars, const ParameterSet& params) const;
  /// The unit quaternion written, continuous in the angle (no canonical sign): rotvec u φ and
  /// axis_angle give (cos φ/2, u sin φ/2), so φ = 2π gives −1 and φ = 4π gives 1 again; quat is
  /// normalized as written; compose is the Hamilton product of its factors' quaternions.
  /// The other forms are matrices, whose quaternion has no continuous sign: SceneError.
  so3::Quaternion quaternion(const Variables& vars, const ParameterSet& params) const;
  /// Expression nodes of one evaluation, plus one per rotation, every use of a defined rotation
  /// counted (saturating at the largest size_t): the work of evaluate(), not counting the
  /// defined expressions its expressions use (the evaluation's WorkBudget counts those). Linear
  /// in the written tree: a defined rotation's size is counted once, when it is parsed.
  std::size_t size() const;
};

/// The one-key object forms above (rotvec, axis_angle, …), in order, each as the field of its
/// key; and the fields of the axis_angle, euler and slerp objects (tables "axis_angle", "euler",
/// "slerp").
const std::vector<Field>& rotation_forms();
const FieldTable& axis_angle_fields();
const FieldTable& euler_fields();
const FieldTable& slerp_fields();
/// "rotvec, axis_angle, …, track": the forms' keys for messages.
std::string rotation_form_names();

/// The variables of Euler-angle expressions for `seq`: `singular`, the singular value of the
/// middle angle (0 for proper sequences, π/2 for Tait–Bryan ones), and `away`, the direction
/// from it into the canonical range (+1 proper, −1 Tait–Bryan), so `singular + away * d` is a
/// middle angle at distance d from the singularity for every sequence; then `vars`.
Variables euler_variables(const Variables& vars, const so3::Sequence& seq);

/// A sequence string ("ZYZ") or "$name" of a choice parameter holding one; throws SceneError.
so3::Sequence resolve_sequence(const std::string& text, const ParameterSet& params);

}  // namespace rotviz::scene
