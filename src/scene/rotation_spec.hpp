#pragma once
// A rotation written in a scene file, in any of the lecture's coordinate systems, with
// expressions for its numbers. The JSON keys are those of `rotviz convert`:
//   {"rotvec": V} | {"axis_angle": {"axis": V, "angle": S}} | {"quat": [w, x, y, z]}
//   | {"euler": {"seq": "ZYZ" or "$param", "angles": [a, b, c]}} | {"matrix": [[..], [..], [..]]}
//   | {"compose": [R1, R2, ...]}  (R1 · R2 · …, i.e. R2 is applied first in world coordinates)
//   | {"slerp": {"from": R0, "to": R1, "t": S}}  (shortest-path spherical interpolation)
//   | "identity"
#include "scene/expression.hpp"
#include "scene/parameter.hpp"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace rotviz::scene {

struct RotationSpec {
  enum class Kind { identity, rotvec, axis_angle, quat, euler, matrix, compose, slerp };
  Kind kind = Kind::identity;
  std::vector<Expression> numbers;  // rotvec: 1 vector; axis_angle: axis, angle; quat: 4; euler: 3;
                                    // matrix: 9 (row-major)
  std::string sequence;             // euler: "ZYZ", or "$name" of a choice parameter
  std::vector<RotationSpec> factors;  // compose; slerp: from, to (and numbers[0] is t)

  /// Reads the JSON form above; `where` names the place in the file for error messages.
  static RotationSpec parse(const nlohmann::json& j, const std::string& where);
  /// The rotation matrix R (body → world). Throws SceneError with `where` context.
  Eigen::Matrix3d evaluate(const Variables& vars, const ParameterSet& params) const;
  /// Expression nodes of one evaluation, plus one per rotation: the work of evaluate().
  std::size_t size() const;
};

}  // namespace rotviz::scene
