#pragma once
// The small JSON reader and writer behind `rotviz convert`: one line in, one line out, fast.
// The reader is strict RFC 8259 plus Python's NaN / Infinity / -Infinity tokens (so that such
// input is reported as "not finite" rather than as malformed), rejects duplicate keys and limits
// nesting depth; errors carry the column. The writer formats doubles with std::to_chars
// (shortest round-trip).
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotviz::convert {

/// A parsed JSON value. `raw` is the exact text of the value in the line (used to echo "id").
struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;                                      // decoded, for Type::String
  std::vector<JsonValue> items;                            // Type::Array
  std::vector<std::pair<std::string, JsonValue>> members;  // Type::Object, in input order
  std::string_view raw;

  /// The member with this key, or nullptr. Precondition: type == Object.
  const JsonValue* find(std::string_view key) const;
};

/// Malformed JSON; what() says what was expected and at which column (1-based).
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parse one complete JSON text (leading/trailing whitespace allowed). Throws JsonError.
JsonValue parse_json(std::string_view text);

/// The reader's fast path for the commonest line, exactly {"quat": [w, x, y, z]} (whitespace
/// between tokens allowed, nothing else): the four numbers, read as parse_json reads them.
/// Returns false for anything else, and for whatever parse_json would answer otherwise than with
/// four finite numbers (NaN, 1e999, a bad number): the caller then takes the general path, so
/// values and errors are the same on both paths. Allocates nothing.
bool parse_quat_line(std::string_view line, double (&q)[4]);

/// "a number", "a string", "an array", ... for error messages.
std::string_view describe(JsonValue::Type t);

/// Append the shortest round-trip decimal of a finite double; -0 is written as 0.
void append_number(std::string& out, double v);
/// Append a JSON string literal (quotes, escapes). The literal is valid UTF-8 JSON whatever s
/// holds: a byte of s that starts no valid UTF-8 character is written as the text \xNN.
void append_string(std::string& out, std::string_view s);

}  // namespace rotviz::convert
