#include "app/convert/convert_line.hpp"

#include "so3/error.hpp"

#include <exception>

namespace rotviz::convert {

bool convert_line(std::string_view line, long number, const Request& req, const Options& opt,
                  std::string& out) {
  const size_t mark = out.size();
  std::string_view id;
  try {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos)
      throw so3::InputError("empty line; every line must hold one JSON object");
    if (!valid_utf8(line)) throw so3::InputError("the line is not valid UTF-8");
    const JsonValue v = parse_json(line);
    if (v.type == JsonValue::Type::Object)
      if (const JsonValue* idv = v.find("id")) id = idv->raw;
    const Rotation rot = rotation_from_line(v, opt);
    out += '{';
    if (!id.empty()) {
      out += "\"id\":";
      out += id;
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
    out += id;
  }
  out += "}\n";
}

}  // namespace rotviz::convert
