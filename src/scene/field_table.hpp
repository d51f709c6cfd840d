#pragma once
// The fields of one JSON object of the scene format (an element type, the camera block, a
// timeline track, …): key, kind, default, range, lengths, allowed words and description. These
// tables are the one statement of the format: FieldTable::check enforces every one of them
// (keys, JSON types, required fields, words, patterns, lengths, counts, ranges of numbers written
// as numbers, the rules across fields) before a parser reads the object, the parsers take their
// defaults from them, and `rotviz schema` writes the same tables as a JSON Schema
// (scene_schema.hpp), so the format, its schema and its error messages cannot drift apart. What
// a parser still checks itself is what no table states: the value of an expression once
// evaluated, a name's meaning, a rule between a value and another object.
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
  std::string pattern_words;  ///< what `pattern` allows, in words, for the error message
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
  Field matching(std::string pattern, std::string words) const;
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
  /// Throws SceneError, naming the place ("WHERE.key: …"), if `j` breaks the table: not an
  /// object, a key the table does not list (with did-you-mean, then the allowed keys in table
  /// order), a required field missing, a value of the wrong JSON type for its kind, a word not
  /// among `words`, a text outside its lengths or `pattern`, a list of the wrong length, a
  /// number written as a number outside [minimum, maximum], or a rule across fields broken.
  void check(const nlohmann::json& j, const std::string& where) const;
  /// The keys, in table order.
  std::vector<std::string> keys() const;
  /// The expression `key`: a required field must be present; an optional one takes its default.
  Expression expression(const nlohmann::json& j, const std::string& key,
                        const std::string& where) const;
  /// The colour `key`, or its default colour name.
  Color color(const nlohmann::json& j, const std::string& key, const std::string& where) const;
  /// The readers below take values `check` has passed: they read, they do not check again.
  /// The string `key` (a text or a word), or its default ("" without one).
  std::string string(const nlohmann::json& j, const std::string& key) const;
  /// The flag `key`, or its default (false without one).
  bool flag(const nlohmann::json& j, const std::string& key) const;
  /// The text `key` with {expression} fields, or an empty text.
  TextTemplate text(const nlohmann::json& j, const std::string& key,
                    const std::string& where) const;
  /// The texts `key` (exactly out.size() of them, by the table), when present; absent leaves
  /// `out` as it is.
  void texts(const nlohmann::json& j, const std::string& key, std::vector<TextTemplate>& out,
             const std::string& where) const;
  /// The list `key` of expressions (scalars, vectors), or its default (JSON text).
  std::vector<Expression> expressions(const nlohmann::json& j, const std::string& key,
                                      const std::string& where) const;
};

/// The element tables prefix every element's fields with these two.
Field element_type_field(const std::string& type);
Field element_visible_field();

}  // namespace rotviz::scene
