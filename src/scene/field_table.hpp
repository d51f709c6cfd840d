#pragma once
// The fields of one JSON object of the scene format (an element type, the camera block, a
// timeline track, …): key, kind, default, range and description. The parsers read their keys,
// required fields and defaults from these tables, and `rotviz schema` writes the same tables as
// a JSON Schema (scene_schema.hpp), so the format and its schema cannot drift apart.
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/text_template.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rotviz::scene {

/// What a field holds, as the schema describes it.
enum class FieldKind {
  scalar,       ///< a number or an expression string
  vector,       ///< an expression string or [x, y, z] of numbers and expression strings
  value,        ///< any expression: a number, a string or [x, y, z]
  setting,      ///< a parameter's value: an expression, or true or false
  scalars,      ///< exactly `count` scalars
  vectors,      ///< `count` to `limit` vectors
  matrix,       ///< 3 rows of 3 scalars (row-major)
  color,        ///< a colour name or "#rrggbb" / "#rrggbbaa"
  text,         ///< a string (a template with {expression} fields where the parser reads one)
  texts,        ///< exactly `count` strings
  strings,      ///< 1 to `limit` strings
  string_rows,  ///< at most `limit` lists of 1 to `limit` strings
  flag,         ///< true or false
  word,         ///< one of `words`
  sequence,     ///< an Euler sequence such as "ZYZ", or "$name" of a choice parameter
  rotation,     ///< a rotation (rotation_spec.hpp)
  rotations,    ///< a non-empty list of rotations
  keys,         ///< 1 to `limit` pairs [seconds, value], the value of kind `item`
  integer,      ///< a whole JSON number in [minimum, maximum]
  object,       ///< the object the schema's $defs entry `ref` describes
  objects,      ///< a list of at most `limit` objects of $defs entry `ref`
  any,          ///< any JSON value
};

struct Field {
  std::string key;
  FieldKind kind = FieldKind::any;
  std::string description;
  std::optional<std::string> fallback;  ///< the default as the parser reads it: an expression
                                        ///< text, a colour name, a word, "true"/"false"
  bool required = false;
  std::optional<double> minimum, maximum;  ///< for numbers written as numbers
  bool exclusive_minimum = false;
  std::size_t count = 0, limit = 0;
  std::vector<std::string> words;
  std::string pattern;  ///< text: an ECMA-262 regular expression the string matches
  std::string ref;
  FieldKind item = FieldKind::any;  ///< keys: the kind of each key's value

  Field(std::string key, FieldKind kind, std::string description);
  Field defaults(std::string text) const;
  Field needed() const;
  Field between(double lo, double hi, bool exclusive_lo = false) const;
  Field sized(std::size_t count, std::size_t limit = 0) const;
  Field one_of(std::vector<std::string> words) const;
  Field refers(std::string ref) const;
  Field of(FieldKind item) const;
  Field matching(std::string pattern) const;
};

/// The fields of one object; `name` is its $defs entry in the schema.
struct FieldTable {
  std::string name;
  std::string description;
  std::vector<Field> fields;
  /// Rules across fields, checked by the parser and stated in the schema: at most one of
  /// `exclusive` (exactly one with `exclusive_required`), and each `dependent` pair's first key
  /// only with its second.
  std::vector<std::string> exclusive{};
  bool exclusive_required = false;
  std::vector<std::pair<std::string, std::string>> dependent{};

  /// The field `key`; asserts that the table has it (a parser asking for another is a bug).
  const Field& field(const std::string& key) const;
  /// Throws SceneError if `j` is not an object or has a key the table does not list (the
  /// message lists the allowed keys in table order).
  void check_keys(const nlohmann::json& j, const std::string& where) const;
  /// The expression `key`: a required field must be present; an optional one takes its default.
  Expression expression(const nlohmann::json& j, const std::string& key,
                        const std::string& where) const;
  /// The colour `key`, or its default colour name.
  Color color(const nlohmann::json& j, const std::string& key, const std::string& where) const;
};

/// The element tables prefix every element's fields with these two.
Field element_type_field(const std::string& type);
Field element_visible_field();

}  // namespace rotviz::scene
