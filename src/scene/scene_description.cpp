#include "scene/scene_description.hpp"

#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "scene/user_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <set>

namespace rotviz::scene {
namespace {

using nlohmann::json;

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

std::string string_field(const json& j, const char* key, const std::string& where,
                         const std::string& fallback) {
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (!it->is_string()) throw SceneError(where + "." + key + ": expected a string");
  return it->get<std::string>();
}

// A title or description: bounded, since the title is copied into every PNG written.
std::string bounded_text(const json& j, const char* key, const std::string& where) {
  std::string text = string_field(j, key, where, "");
  if (text.size() > kMaxTextBytes) {
    throw SceneError(where + "." + key + ": " + std::to_string(text.size()) +
                     " bytes; the limit is " + std::to_string(kMaxTextBytes));
  }
  return text;
}

// The scene's name names the default output file renders/NAME.png, so it must be a plain file
// name: no '/', no "..", nothing hidden.
std::string scene_name(const json& j, const std::string& origin) {
  const std::string name = string_field(j, "name", origin, "");
  if (name.empty()) throw SceneError(origin + ": a scene needs a \"name\"");
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (!plain || name.size() > kMaxNameLength || name[0] == '.') {
    throw SceneError(origin + ".name: '" + printable_text(name, kMaxNameLength) +
                     "' is not allowed (1 to " + std::to_string(kMaxNameLength) +
                     " of the characters A-Z a-z 0-9 - _ ., not starting with '.')");
  }
  return name;
}

// A list member of at most `limit` entries; an empty list when absent.
const json& bounded_list(const json& j, const char* key, std::size_t limit,
                         const std::string& where) {
  static const json empty = json::array();
  const auto it = j.find(key);
  if (it == j.end()) return empty;
  if (!it->is_array()) throw SceneError(where + "." + key + ": expected a list");
  if (it->size() > limit) {
    throw SceneError(where + "." + key + ": " + std::to_string(it->size()) +
                     " entries; the limit is " + std::to_string(limit));
  }
  return *it;
}
Eigen::Vector3d constant_vector(const Expression& e, const std::string& where) {
  try {
    return e.vector(nullptr);
  } catch (const SceneError& err) {
    throw SceneError(where + ": " + err.what());
  }
}

// An optional text with {expression} fields, empty when absent.
TextTemplate text_field(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) return {};
  if (!it->is_string()) throw SceneError(where + "." + key + ": expected a string");
  return TextTemplate::parse(it->get<std::string>(), where + "." + key);
}

// An optional boolean member, false when absent.
bool flag(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) return false;
  if (!it->is_boolean()) throw SceneError(where + "." + key + ": expected true or false");
  return it->get<bool>();
}

ParameterType parse_type(const std::string& s, const std::string& where) {
  for (ParameterType t : {ParameterType::number, ParameterType::angle, ParameterType::integer,
                          ParameterType::boolean, ParameterType::vec3, ParameterType::choice}) {
    if (s == to_string(t)) return t;
  }
  throw SceneError(where + ".type: unknown type '" + s +
                   "' (allowed: number, angle, integer, boolean, vec3, choice)");
}

ParameterValue json_value(const ParameterSpec& spec, const json& j, const std::string& where) {
  try {
    switch (spec.type) {
      case ParameterType::boolean:
        if (!j.is_boolean()) throw SceneError("expected true or false");
        return j.get<bool>();
      case ParameterType::choice:
        if (!j.is_string()) throw SceneError("expected one of the choices");
        return j.get<std::string>();
      case ParameterType::vec3:
        return parse_expression(j, where).vector(nullptr);
      default:
        return parse_expression(j, where).scalar(nullptr);
    }
  } catch (const SceneError& e) {
    throw SceneError(where + ": " + e.what());
  }
}

ParameterSpec parse_parameter(const json& j, const std::string& where) {
  check_keys(j, where, {"name", "type", "default", "description", "min", "max", "choices"});
  ParameterSpec p;
  p.name = string_field(j, "name", where, "");
  if (p.name.empty()) throw SceneError(where + ": a parameter needs a non-empty \"name\"");
  const std::string here = where + " ('" + p.name + "')";
  p.type = parse_type(string_field(j, "type", here, ""), here);
  p.description = string_field(j, "description", here, "");
  if (j.contains("min")) p.min = parse_expression(j["min"], here + ".min").scalar(nullptr);
  if (j.contains("max")) p.max = parse_expression(j["max"], here + ".max").scalar(nullptr);
  if (j.contains("choices")) {
    const json& choices = bounded_list(j, "choices", kMaxChoices, here);
    if (choices.empty()) throw SceneError(here + ".choices: expected a non-empty list of strings");
    for (const json& c : choices) {
      if (!c.is_string()) throw SceneError(here + ".choices: expected strings");
      p.choices.push_back(c.get<std::string>());
    }
  }
  if (p.type == ParameterType::choice && p.choices.empty()) {
    throw SceneError(here + ": a choice parameter needs \"choices\"");
  }
  p.default_value = json_value(p, require(j, "default", here), here + ".default");
  check_value(p, p.default_value);
  return p;
}

Element parse_element(const json& j, const std::string& where) {
  Element e;
  e.where = where;
  const std::string type = string_field(j, "type", where, "");
  if (j.contains("visible")) e.visible = parse_expression(j["visible"], where + ".visible");
  auto color = [&](const char* fallback) { return color_or(j, "color", fallback, where); };
  auto expr = [&](const char* key, const char* fallback) {
    return expression_or(j, key, fallback, where);
  };
  if (type == "frame") {
    check_keys(j, where, {"type", "visible", "rotation", "origin", "scale", "style", "labels"});
    FrameElement f;
    parse_texts(j, "labels", f.labels, "the x, y and z arrows", where);
    if (j.contains("rotation")) f.rotation = RotationSpec::parse(j["rotation"], where + ".rotation");
    f.origin = expr("origin", "[0, 0, 0]");
    f.scale = expr("scale", "1");
    const std::string style = string_field(j, "style", where, "body");
    if (style != "body" && style != "world") {
      throw SceneError(where + ".style: expected \"body\" or \"world\", got '" + style + "'");
    }
    f.world = style == "world";
    e.shape = f;
  } else if (type == "arrow") {
    check_keys(j, where, {"type", "visible", "from", "to", "radius", "color", "label"});
    e.shape = ArrowElement{expr("from", "[0, 0, 0]"),
                           parse_expression(require(j, "to", where), where + ".to"),
                           expr("radius", "0.02"), color("neutral"), text_field(j, "label", where)};
  } else if (type == "axis") {
    check_keys(j, where, {"type", "visible", "direction", "through", "length", "color", "label"});
    e.shape = AxisElement{parse_expression(require(j, "direction", where), where + ".direction"),
                          expr("through", "[0, 0, 0]"), expr("length", "1.5"), color("axis"),
                          text_field(j, "label", where)};
  } else if (type == "sphere") {
    check_keys(j, where, {"type", "visible", "center", "radius", "color", "occluder", "label"});
    e.shape = SphereElement{expr("center", "[0, 0, 0]"), expr("radius", "0.05"), color("point"),
                            flag(j, "occluder", where), text_field(j, "label", where)};
  } else if (type == "tube") {
    check_keys(j, where, {"type", "visible", "points", "radius", "color", "hidden"});
    TubeElement t;
    t.hidden = flag(j, "hidden", where);
    require(j, "points", where);
    const json& pts = bounded_list(j, "points", kMaxTubePoints, where);
    if (pts.size() < 2) throw SceneError(where + ".points: expected at least 2 points");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      t.points.push_back(parse_expression(pts[i], where + ".points[" + std::to_string(i) + "]"));
    }
    t.radius = expr("radius", "0.01");
    t.color = color("neutral");
    e.shape = t;
  } else if (type == "trail") {
    check_keys(j, where, {"type", "visible", "rotation", "point", "from", "to", "samples", "radius",
                          "color", "hidden", "label"});
    TrailElement t;
    t.label = text_field(j, "label", where);
    t.hidden = flag(j, "hidden", where);
    t.rotation = RotationSpec::parse(require(j, "rotation", where), where + ".rotation");
    t.point = parse_expression(require(j, "point", where), where + ".point");
    t.from = expr("from", "0");
    t.to = expr("to", "t");
    t.samples = expr("samples", "128");
    t.radius = expr("radius", "0.012");
    t.color = color("neutral");
    e.shape = t;
  } else if (type == "ring") {
    check_keys(j, where,
               {"type", "visible", "center", "normal", "radius", "thickness", "color", "label"});
    e.shape = RingElement{expr("center", "[0, 0, 0]"), expr("normal", "[0, 0, 1]"),
                          expr("radius", "1"),       expr("thickness", "0.02"),
                          color("neutral"),          text_field(j, "label", where)};
  } else if (type == "gimbal") {
    e.shape = parse_gimbal(j, where);
  } else if (type == "sphere_grid") {
    e.shape = parse_sphere_grid(j, where);
  } else if (type == "orbit") {
    e.shape = parse_orbit(j, where);
  } else if (type == "quaternion_path") {
    e.shape = parse_quaternion_path(j, where);
  } else if (type == "patch") {
    check_keys(j, where, {"type", "visible", "center", "pole", "radius", "theta", "color"});
    PatchElement p{expr("center", "[0, 0, 0]"), expr("pole", "[0, 0, 1]"), expr("radius", "1"),
                   Expression::constant(0.0), Expression::parse("pi"), color("neutral")};
    if (j.contains("theta")) {
      const auto range = parse_expressions(j["theta"], 2, where + ".theta");
      p.theta0 = range[0];
      p.theta1 = range[1];
    }
    e.shape = p;
  } else if (type == "label") {
    check_keys(j, where, {"type", "visible", "at", "away", "text", "color"});
    if (!j.contains("text")) throw SceneError(where + ": a label needs \"text\"");
    e.shape = LabelElement{parse_expression(require(j, "at", where), where + ".at"),
                           expr("away", "[0, 0, 0]"), text_field(j, "text", where),
                           color("neutral")};
  } else {
    throw SceneError(where + ".type: unknown element type '" + type +
                     "' (allowed: frame, arrow, axis, sphere, tube, trail, ring, gimbal, "
                     "sphere_grid, orbit, patch, quaternion_path, label)");
  }
  return e;
}

// {"columns": [..], "rows": [[..], ..]}: strings, every row as long as the header.
Table parse_table(const json& j, const std::string& where) {
  check_keys(j, where, {"columns", "rows"});
  auto strings = [&](const json& a, const std::string& here) {
    if (!a.is_array() || a.empty() || a.size() > kMaxTableCells) {
      throw SceneError(here + ": expected 1 to " + std::to_string(kMaxTableCells) + " strings");
    }
    std::vector<std::string> out;
    for (const json& c : a) {
      if (!c.is_string()) throw SceneError(here + ": expected strings");
      out.push_back(c.get<std::string>());
    }
    return out;
  };
  Table t;
  t.header = strings(require(j, "columns", where), where + ".columns");
  const json& rows = require(j, "rows", where);
  if (!rows.is_array() || rows.size() > kMaxTableCells) {
    throw SceneError(where + ".rows: expected at most " + std::to_string(kMaxTableCells) + " rows");
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string here = where + ".rows[" + std::to_string(i) + "]";
    t.rows.push_back(strings(rows[i], here));
    if (t.rows.back().size() != t.header.size()) {
      throw SceneError(here + ": " + std::to_string(t.rows.back().size()) + " cells for " +
                       std::to_string(t.header.size()) + " columns");
    }
  }
  return t;
}

// A parameter every scene has; a scene may not declare one of the same name.
void add_reserved(SceneDescription& d, ParameterSpec p, const char* hint) {
  for (const ParameterSpec& q : d.parameters) {
    if (q.name == p.name) {
      throw SceneError(d.name + ": parameter '" + p.name + "' is reserved (" + hint + ")");
    }
  }
  check_value(p, p.default_value);
  d.parameters.push_back(std::move(p));
}

// The camera block's values become the defaults of the standard camera parameters.
void parse_camera(const json& j, SceneDescription& d) {
  const std::string where = d.name + ": camera";
  if (!j.is_null()) {
    check_keys(j, where, {"projection", "azimuth", "elevation", "distance", "fov", "target"});
  }
  const json empty = json::object();
  const json& c = j.is_null() ? empty : j;
  const std::string projection = string_field(c, "projection", where, "perspective");
  auto constant = [&](const char* key, const char* fallback) {
    return constant_scalar(c, key, fallback, where);
  };
  auto add = [&](ParameterSpec p) {
    add_reserved(d, std::move(p), "every scene has it; set its default in \"camera\"");
  };
  add({"camera.projection", ParameterType::choice, projection,
       "perspective, or orthographic for textbook views", {}, {}, {"perspective", "orthographic"}});
  add({"camera.azimuth", ParameterType::angle, constant("azimuth", "35 * deg"),
       "camera angle about the world z axis, from +x towards +y", {}, {}, {}});
  add({"camera.elevation", ParameterType::angle, constant("elevation", "25 * deg"),
       "camera angle above the xy plane", -1.55, 1.55, {}});
  add({"camera.distance", ParameterType::number, constant("distance", "6"),
       "distance from the target to the camera", 0.1, 1000.0, {}});
  add({"camera.fov", ParameterType::angle, constant("fov", "30 * deg"),
       "vertical field of view (orthographic views frame the same height at the target)", 0.01,
       3.0, {}});
  add({"camera.target", ParameterType::vec3,
       constant_vector(expression_or(c, "target", "[0, 0, 0]", where), where + ".target"),
       "the point the camera looks at", {}, {}, {}});
}

}  // namespace

SceneDescription parse_scene(const std::string& json_text, const std::string& origin) {
  if (json_text.size() > kMaxSceneFileBytes) {  // before any parsing or allocation
    throw SceneError(origin + ": " + std::to_string(json_text.size()) +
                     " bytes of scene JSON; the limit is " + std::to_string(kMaxSceneFileBytes));
  }
  json j;
  try {
    // Refused while parsing, before deeper values exist (see kMaxJsonDepth).
    const json::parser_callback_t depth_limit = [&](int depth, json::parse_event_t, json&) {
      if (depth > kMaxJsonDepth) {
        throw SceneError(origin + ": JSON nested more than " + std::to_string(kMaxJsonDepth) +
                         " deep");
      }
      return true;
    };
    j = json::parse(json_text, depth_limit);
  } catch (const json::parse_error& e) {
    // nlohmann's "[json.exception...] parse error at line L, column C: WHAT": keep WHAT, which
    // ends with the text last read (it may hold ": " itself, or any bytes: SceneError keeps
    // them printable).
    std::string what = e.what();
    const std::size_t column = what.find(", column ");
    const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw SceneError(origin + ": malformed JSON at " + line_column(json_text, e.byte - (e.byte > 0)) +
                     ": " + what);
  } catch (const json::out_of_range& e) {
    // A number beyond the range of a double (1e999): found by fuzzing; it used to escape as an
    // uncaught exception and abort.
    const std::string what = e.what();
    throw SceneError(origin + ": malformed JSON: " + what.substr(what.find(']') + 2) +
                     " (numbers must lie within ±1.8e308)");
  }
  check_keys(j, origin, {"name", "title", "caption", "description", "parameters", "readout",
                         "table", "labels", "show_title", "timeline", "camera", "lights", "ambient",
                         "elements"});
  SceneDescription d;
  d.source = json_text;
  d.name = scene_name(j, origin);
  d.title = bounded_text(j, "title", origin);
  d.caption = text_field(j, "caption", origin);
  if (j.contains("table")) d.table = parse_table(j["table"], origin + ".table");
  d.description = bounded_text(j, "description", origin);

  std::set<std::string> names;
  const json& parameters = bounded_list(j, "parameters", kMaxParameters, origin);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    ParameterSpec p =
        parse_parameter(parameters[i], origin + ".parameters[" + std::to_string(i) + "]");
    if (!names.insert(p.name).second) {
      throw SceneError(origin + ": parameter '" + p.name + "' is declared twice");
    }
    d.parameters.push_back(std::move(p));
  }
  parse_camera(j.value("camera", json()), d);
  add_reserved(d, {"labels", ParameterType::boolean, !j.contains("labels") || flag(j, "labels", origin),
                   "draw the text labels of axes, vectors, points and angles", {}, {}, {}},
               "every scene has it");
  add_reserved(d, {"title", ParameterType::boolean, !j.contains("show_title") || flag(j, "show_title", origin),
                   "draw the scene's title at the top and its caption at the bottom", {}, {}, {}},
               "every scene has it");
  if (j.contains("readout")) {
    d.readout = parse_readout(j["readout"], origin + ".readout");
    add_reserved(d, {"readout", ParameterType::boolean, d.readout->show,
                     "draw the rotation in all five coordinate systems (matrix, Euler angles, "
                     "axis-angle, rotation vector, quaternion)", {}, {}, {}},
                 "a scene with a \"readout\" block has it");
  }

  if (j.contains("timeline")) {
    d.timeline = parse_timeline(j["timeline"], origin + ".timeline", d.parameters);
  }
  if (j.contains("lights")) {
    if (!j["lights"].is_array() || j["lights"].size() > 4) {
      throw SceneError(origin + ".lights: expected a list of at most 4 lights");
    }
    for (std::size_t i = 0; i < j["lights"].size(); ++i) {
      const std::string where = origin + ".lights[" + std::to_string(i) + "]";
      const json& l = j["lights"][i];
      check_keys(l, where, {"direction", "intensity"});
      d.lights.push_back({constant_vector(parse_expression(require(l, "direction", where), where),
                                          where + ".direction"),
                          constant_scalar(l, "intensity", "1", where)});
    }
  } else {
    // Key light from the upper left, a soft fill from the right, a little light from the front.
    d.lights = {{{-0.45, 0.65, 0.62}, 0.75}, {{0.7, 0.05, 0.7}, 0.25}, {{0.0, -0.3, 1.0}, 0.12}};
  }
  if (j.contains("ambient")) d.ambient = constant_scalar(j, "ambient", "0.35", origin);
  const json& elements = bounded_list(j, "elements", kMaxElements, origin);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    d.elements.push_back(
        parse_element(elements[i], origin + ".elements[" + std::to_string(i) + "]"));
  }
  return d;
}

}  // namespace rotviz::scene
