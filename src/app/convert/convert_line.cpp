#include "app/convert/convert_line.hpp"

#include "scene/user_text.hpp"
#include "so3/error.hpp"

#include <exception>

namespace rotviz::convert {

namespace {

// Whether a parsed value is RFC 8259 JSON: the reader also takes NaN, Infinity and -Infinity
// (to report them as not finite), and an "id" holding one cannot be echoed into the output.
bool strict_json(const JsonValue& v) {
  switch (v.type) {
    case JsonValue::Type::Number:
      return !v.raw.empty() && v.raw.back() >= '0' && v.raw.back() <= '9';
    case JsonValue::Type::Array:
      for (const JsonValue& item : v.items)
        if (!strict_json(item)) return false;
      return true;
    case JsonValue::Type::Object:
      for (const auto& m : v.members)
        if (!strict_json(m.second)) return false;
      return true;
    default:
      return true;
  }
}

// Appends the "id" value's text without the whitespace between its tokens: the echo then holds
// no tab or carriage return (a bare CR splits a "line" for some readers).
void append_id(std::string& out, std::string_view raw) {
  bool in_string = false;
  for (size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (in_string) {
      out += c;
      if (c == '\\') {
        out += raw[++i];  // the escaped character (the reader checked there is one)
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
      out += c;
      in_string = c == '"';
    }
  }
}

}  // namespace

bool convert_line(std::string_view line, long number, const Request& req, const Options& opt,
                  std::string& out) {
  const size_t mark = out.size();
  std::string_view id;
  try {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    double c[4];
    if (parse_quat_line(line, c)) {  // ASCII only, so valid UTF-8; four finite numbers
      out += '{';
      append_json_members(out, rotation_from_quat(c), req, opt);
      out += "}\n";
      return true;
    }
    if (line.find_first_not_of(" \t") == std::string_view::npos)
      throw so3::InputError("empty line; every line must hold one JSON object");
    if (const size_t bad = scene::first_invalid_utf8(line); bad != std::string_view::npos)
      throw so3::InputError("the line is not valid UTF-8: byte " +
                            scene::printable_char_at(line, bad) + " at column " +
                            std::to_string(bad + 1));
    const JsonValue v = parse_json(line);
    if (v.type == JsonValue::Type::Object) {
      if (const JsonValue* idv = v.find("id")) {
        if (!strict_json(*idv))
          throw so3::InputError("\"id\" holds NaN or Infinity, which JSON output cannot echo");
        id = idv->raw;
      }
    }
    const Rotation rot = rotation_from_line(v, opt);
    out += '{';
    if (!id.empty()) {
      out += "\"id\":";
      append_id(out, id);
      out += ',';
    }
    append_json_members(out, rot, req, opt);
    out += "}\n";
    return true;
  } catch (const std::exception& e) {  // InputError, JsonError, and never a crash on bad_alloc
    out.resize(mark);
    append_line_error(out, e.what(), number, id);
    return false;
  }
}

void append_line_error(std::string& out, std::string_view message, long number,
                       std::string_view id) {
  out += "{\"error\":";
  append_string(out, message);
  out += ",\"line\":";
  out += std::to_string(number);
  if (!id.empty()) {
    out += ",\"id\":";
    append_id(out, id);
  }
  out += "}\n";
}

}  // namespace rotviz::convert
