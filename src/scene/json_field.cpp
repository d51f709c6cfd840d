#include "scene/json_field.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <algorithm>
#include <cstring>

namespace rotviz::scene {
namespace {

// Line and column of a byte offset, for JSON syntax errors.
std::string line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

template <class Json>
Json parse_json_text(const std::string& text, const std::string& origin, int max_depth) {
  using json = Json;
  try {
    // Refused while parsing, before deeper values exist (see kMaxJsonDepth).
    const typename json::parser_callback_t depth_limit = [&](int depth,
                                                             typename json::parse_event_t, json&) {
      if (depth > max_depth) {
        throw SceneError(origin + ": JSON nested more than " + std::to_string(max_depth) + " deep");
      }
      return true;
    };
    return json::parse(text, depth_limit);
  } catch (const typename json::parse_error& e) {
    // nlohmann's "[json.exception...] parse error at line L, column C: WHAT": keep WHAT up to
    // "; last read: '…'", which quotes the bytes of the file. A file that is not JSON may be
    // anything (a key, a password file), so no byte of it is quoted until it parsed as JSON: the
    // message says where (line and column) and what the parser expected (issue 31).
    std::string what = e.what();
    const std::size_t column = what.find(", column ");
    const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    const std::size_t quote = what.find("; last read: ");
    if (quote != std::string::npos) what.resize(quote);
    throw SceneError(origin + ": malformed JSON at " + line_column(text, e.byte - (e.byte > 0)) +
                     ": " + what);
  } catch (const typename json::out_of_range& e) {
    // A number beyond the range of a double (1e999): found by fuzzing; it used to escape as an
    // uncaught exception and abort.
    const std::string what = e.what();
    throw SceneError(origin + ": malformed JSON: " + what.substr(what.find(']') + 2) +
                     " (numbers must lie within ±1.8e308)");
  }
}

template nlohmann::json parse_json_text<nlohmann::json>(const std::string&, const std::string&,
                                                        int);
template nlohmann::ordered_json parse_json_text<nlohmann::ordered_json>(const std::string&,
                                                                        const std::string&, int);

void check_keys(const nlohmann::json& j, const std::string& where,
                std::initializer_list<const char*> allowed) {
  check_keys(j, where, std::vector<const char*>(allowed));
}

void check_keys(const nlohmann::json& j, const std::string& where,
                const std::vector<const char*>& allowed) {
  if (!j.is_object()) throw SceneError(where + ": expected an object");
  for (const auto& item : j.items()) {
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return item.key() == a; });
    if (!known) {
      throw SceneError(
          where + ": " +
          unknown_key(item.key(), std::vector<std::string>(allowed.begin(), allowed.end())));
    }
  }
}

std::string unknown_key(const std::string& key, const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  return "unknown key '" + printable_text(key, kQuotedChars) + "'" + did_you_mean(key, allowed) +
         " (allowed: " + list + ")";
}

const nlohmann::json& require(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw SceneError(where + ": missing key '" + key + "'");
  return *it;
}

Expression parse_expression(const nlohmann::json& j, const std::string& where) {
  try {
    if (j.is_number()) return Expression::constant(j.get<double>()).placed(where);
    if (j.is_string()) return Expression::parse(j.get<std::string>()).placed(where);
    if (j.is_array() && j.size() == 3) {
      std::string text = "[";
      for (std::size_t i = 0; i < 3; ++i) {
        if (j[i].is_number()) {
          text += nlohmann::json(j[i].get<double>()).dump();
        } else if (j[i].is_string()) {
          text += "(" + j[i].get<std::string>() + ")";
        } else {
          throw SceneError("component " + std::to_string(i) + " must be a number or an expression");
        }
        text += i < 2 ? ", " : "]";
      }
      return Expression::parse(text).placed(where);
    }
  } catch (const SceneError& e) {
    throw SceneError(where + ": " + e.what());
  }
  throw SceneError(where + ": expected a number, an expression string or [x, y, z]");
}

std::vector<Expression> parse_expressions(const nlohmann::json& j, std::size_t count,
                                          const std::string& where) {
  if (!j.is_array() || j.size() != count) {
    throw SceneError(where + ": expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<Expression> out;
  for (std::size_t i = 0; i < count; ++i) {
    if (!j[i].is_number() && !j[i].is_string()) {
      throw SceneError(where + "[" + std::to_string(i) + "]: expected a number or an expression");
    }
    out.push_back(parse_expression(j[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

Expression expression_or(const nlohmann::json& j, const char* key, const char* fallback,
                         const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) return Expression::parse(fallback).placed(where + "." + key);
  return parse_expression(*it, where + "." + key);
}

double constant_scalar(const nlohmann::json& j, const char* key, const char* fallback,
                       const std::string& where) {
  const Expression e = expression_or(j, key, fallback, where);
  try {
    return e.scalar(nullptr);
  } catch (const SceneError& err) {
    throw placed(where + "." + key, err);
  }
}

Color parse_color_field(const nlohmann::json& j, const std::string& where) {
  if (!j.is_string()) throw SceneError(where + ": expected a colour name or \"#rrggbb\"");
  try {
    return parse_color(j.get<std::string>());
  } catch (const SceneError& e) {
    throw SceneError(where + ": " + e.what());
  }
}

Color color_or(const nlohmann::json& j, const char* key, const char* fallback,
               const std::string& where) {
  return j.contains(key) ? parse_color_field(j[key], where + "." + key) : parse_color(fallback);
}

}  // namespace rotviz::scene
