#pragma once
// The small expression language of scene files: numbers, scalar and vec3 parameters, the time
// variables and a few functions, so a preset can say `"angle * t"` or `"normalize(axis)"`.
//
//   expr    := sum
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := '-' unary | power
//   power   := atom ('^' unary)?
//   atom    := number | name | name '(' expr (',' expr)* ')' | '(' expr ')' | '[' expr ',' expr ',' expr ']'
//
// Constants: pi, tau, deg (= π/180, so `30 * deg` is 30° in radians).
// Functions: sin cos tan asin acos atan atan2 sqrt abs floor min max clamp lerp smoothstep
//            norm dot cross normalize vec, and x y z (a vector's components).
#include "scene/scene_error.hpp"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotviz::scene {

/// A value is a scalar or a 3-vector.
struct Value {
  bool is_vector = false;
  double scalar = 0.0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();

  static Value of(double s) { return {false, s, Eigen::Vector3d::Zero()}; }
  static Value of(const Eigen::Vector3d& v) { return {true, 0.0, v}; }
};

/// Looks a name up; returns nothing for an unknown name.
using Variables = std::function<std::optional<Value>(const std::string& name)>;

/// An evaluation read a name that no variable, parameter or definition has; name() is that
/// name, for suggestions and explanations by the caller who knows the names in scope.
class UnknownName : public SceneError {
 public:
  UnknownName(const std::string& what, std::string name)
      : SceneError(what), name_(std::move(name)) {}
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

class Expression {
 public:
  /// Parses `text`; throws SceneError naming the column and what was expected.
  static Expression parse(const std::string& text);
  static Expression constant(double value);
  static Expression constant(const Eigen::Vector3d& value);

  /// Evaluates; throws SceneError for an unknown name, a type mismatch or a non-finite result.
  Value evaluate(const Variables& variables) const;
  double scalar(const Variables& variables) const;
  Eigen::Vector3d vector(const Variables& variables) const;
  /// The value rounded to a whole number; throws SceneError "`what` must lie in [lo, hi]".
  int count(const Variables& variables, const char* what, int lo, int hi) const;
  /// The names this expression reads (for checking a scene against its parameters).
  std::vector<std::string> names() const;
  const std::string& text() const { return text_; }
  /// This expression read from the place `where` (a JSON path, "FILE.elements[2].to"): its
  /// evaluation errors then begin with that place.
  Expression placed(const std::string& where) const;
  /// The number of nodes of the parsed tree: the work of one evaluation.
  std::size_t size() const { return size_; }

  struct Node;

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
  std::string where_;
  std::size_t size_ = 1;
};

}  // namespace rotviz::scene
