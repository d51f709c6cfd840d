#pragma once
// Named, typed, documented scene parameters, and the `--set name=value` syntax.
#include "scene/expression.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rotviz::scene {

enum class ParameterType { number, angle, integer, boolean, vec3, choice };

/// "number", "angle", "integer", "boolean", "vec3", "choice".
const char* to_string(ParameterType type);
/// Every type, in that order.
const std::vector<ParameterType>& parameter_types();

/// A number (numbers, angles in radians, integers), a flag, a vector or a choice's text.
using ParameterValue = std::variant<double, bool, Eigen::Vector3d, std::string>;

struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::number;
  ParameterValue default_value = 0.0;
  std::string description;
  std::optional<double> min, max;    // numbers, angles and integers
  std::vector<std::string> choices;  // choice
};

/// Human-readable value: angles in radians with degrees in brackets, vectors as [x, y, z].
std::string format_value(const ParameterSpec& spec, const ParameterValue& value);

/// Parses a command-line value for `spec`. Numbers may be expressions of constants
/// ("2*pi", "90*deg"); with `degrees`, an angle's number is read in degrees. Vectors are
/// "x,y,z" or "[x, y, z]". Throws SceneError saying what is allowed.
ParameterValue parse_value(const ParameterSpec& spec, const std::string& text, bool degrees);

/// Checks a value against the spec's type, range and choices; throws SceneError.
void check_value(const ParameterSpec& spec, const ParameterValue& value);

/// Parameter values by name: the defaults with overrides applied.
class ParameterSet {
 public:
  explicit ParameterSet(const std::vector<ParameterSpec>& specs);
  /// Applies "name=value"; throws SceneError for an unknown name (with suggestions), a missing
  /// '=', or a bad value.
  void set(const std::string& assignment, bool degrees);
  void set(const std::string& name, const ParameterValue& value);

  const ParameterValue& get(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<ParameterSpec>& specs() const { return specs_; }
  /// Expression variables: numbers, angles, integers and booleans (1 or 0) as scalars; vectors.
  std::optional<Value> variable(const std::string& name) const;

 private:
  const ParameterSpec& spec(const std::string& name) const;
  std::vector<ParameterSpec> specs_;
  std::map<std::string, ParameterValue> values_;
};

}  // namespace rotviz::scene
