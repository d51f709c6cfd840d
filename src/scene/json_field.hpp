#pragma once
// Reading scene JSON with errors that name the place: "elements[2].color: …".
#include "scene/color.hpp"
#include "scene/expression.hpp"
#include "scene/scene_limits.hpp"
#include "scene/text_template.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace rotviz::scene {

/// Parses JSON text: the one JSON parser of rotviz (every reader calls it, so every parse has a
/// depth limit). Throws SceneError naming `origin`: a syntax error with its line and column,
/// nesting deeper than `max_depth` (refused while parsing, before the deeper values exist, so
/// no recursion over them can run off the stack), a number beyond the range of a double.
/// `Json` is nlohmann::json or nlohmann::ordered_json (which keeps the keys' order).
template <class Json = nlohmann::json>
Json parse_json_text(const std::string& text, const std::string& origin,
                     int max_depth = kMaxJsonDepth);
/// Throws SceneError if `j` is not an object or has a key outside `allowed`.
void check_keys(const nlohmann::json& j, const std::string& where,
                std::initializer_list<const char*> allowed);
void check_keys(const nlohmann::json& j, const std::string& where,
                const std::vector<const char*>& allowed);
/// "unknown key 'K' (did you mean …?) (allowed: …)" (did_you_mean.hpp's bound), for messages.
std::string unknown_key(const std::string& key, const std::vector<std::string>& allowed);
/// The member `key`; throws SceneError if it is missing.
const nlohmann::json& require(const nlohmann::json& j, const char* key, const std::string& where);
/// A number, an expression string, or [x, y, z] of numbers or expression strings.
Expression parse_expression(const nlohmann::json& j, const std::string& where);
/// An array of exactly `count` numbers or expression strings.
std::vector<Expression> parse_expressions(const nlohmann::json& j, std::size_t count,
                                          const std::string& where);
/// `j[key]` as an expression, or `fallback` (itself an expression text) when absent.
Expression expression_or(const nlohmann::json& j, const char* key, const char* fallback,
                         const std::string& where);
/// `j[key]` (or `fallback`) evaluated when the scene is read, with no parameters in scope;
/// throws SceneError naming the field.
double constant_scalar(const nlohmann::json& j, const char* key, const char* fallback,
                       const std::string& where);
/// A colour name or hex string (see parse_color).
Color parse_color_field(const nlohmann::json& j, const std::string& where);
/// `j[key]` as a colour, or the colour `fallback` names when absent.
Color color_or(const nlohmann::json& j, const char* key, const char* fallback,
               const std::string& where);

}  // namespace rotviz::scene
