#pragma once
// Named definitions: the scene's "define" block names an expression (a number or a vector) or a
// rotation once, for use in many places:
//   "define": {"u": "normalize(axis)", "c": "u * dot(u, p)", "phi": "angle * t",
//              "R_B": {"axis_angle": {"axis": [1, 0, 0], "angle": "psi * t"}},
//              "R_C": {"compose": ["R_B", {"axis_angle": {"axis": [0, 1, 0], "angle": "phi"}}]}}
// A defined expression is a name in every expression of the elements, the caption and the
// readout, as a parameter is; it is evaluated where it is used, with the variables there (in a
// trail's rotation, t is the trail's τ), so it gives exactly the value of its text written out
// in parentheses. A defined rotation is a rotation written as its name: "rotation": "R_B", or a
// factor of compose or slerp. Definitions may use parameters, the time variables and each other
// in any order; a cycle, an unknown name, a name already taken and a chain deeper than
// kMaxDefinitionDepth are SceneErrors naming the definition.
#include "scene/expression.hpp"
#include "scene/parameter.hpp"
#include "scene/rotation_spec.hpp"
#include "scene/work_budget.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotviz::scene {

/// A definition's name: an expression name without '.', so it can never be a camera parameter.
inline constexpr const char* kDefinitionNamePattern = "^[A-Za-z_][A-Za-z0-9_]*$";
/// The most definitions of one scene, and the longest chain of definitions using definitions
/// (it bounds the nesting of one evaluation: each level is itself at most kMaxExpressionDepth).
inline constexpr std::size_t kMaxDefinitions = 1000;
inline constexpr std::size_t kMaxDefinitionDepth = 16;

struct Definitions {
  std::map<std::string, Expression> expressions;
  std::map<std::string, std::shared_ptr<const RotationSpec>> rotations;

  /// The value of the defined expression `name` evaluated with `vars`; nothing when no
  /// expression has that name. Throws SceneError when `name` is a defined rotation. Each
  /// evaluation charges `budget` (when given) the expression's nodes first.
  std::optional<Value> value(const std::string& name, const Variables& vars,
                             WorkBudget* budget = nullptr) const;
  /// Finds a defined rotation for RotationSpec::parse; throws SceneError naming `where` and the
  /// defined rotations for an unknown name.
  RotationLookup lookup() const;
};

/// Reads the "define" object; `parameters` are the scene's (camera and switches included), whose
/// names a definition may use but not take.
Definitions parse_definitions(const nlohmann::json& j, const std::string& where,
                              const std::vector<ParameterSpec>& parameters);

}  // namespace rotviz::scene
