#include "scene/scene_description.hpp"

#include "scene/definitions.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "scene/user_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <set>

namespace rotviz::scene {

const FieldTable& scene_fields() {
  static const FieldTable t{
      "scene",
      "a rotviz scene: parameters, a timeline, a camera and the elements drawn (docs/scene-format.md)",
      {Field("name", FieldKind::text,
             "the scene's name, also the default output file renders/NAME.png")
           .sized(1, kMaxNameLength)
           .matching("^[A-Za-z0-9_-][A-Za-z0-9_.-]*$")
           .needed(),
       Field("title", FieldKind::text, "drawn at the top of the figure").sized(0, kMaxTextBytes),
       Field("caption", FieldKind::text,
             "drawn at the bottom, with {expression} fields filled in per frame"),
       Field("description", FieldKind::text, "what the figure shows, for `rotviz describe`")
           .sized(0, kMaxTextBytes),
       Field("parameters", FieldKind::objects, "the scene's named, typed parameters")
           .refers("parameter")
           .sized(0, kMaxParameters),
       Field("readout", FieldKind::object,
             "a rotation shown in all five coordinate systems (adds the parameter `readout`)")
           .refers("readout"),
       Field("table", FieldKind::object, "a table of text drawn beside the figure")
           .refers("table"),
       Field("labels", FieldKind::flag, "draw the text labels of axes, vectors, points and angles")
           .defaults("true"),
       Field("show_title", FieldKind::flag,
             "draw the scene's title at the top and its caption at the bottom")
           .defaults("true"),
       Field("timeline", FieldKind::object, "frames, rate and keyframed tracks")
           .refers("timeline"),
       Field("camera", FieldKind::object,
             "the defaults of the camera parameters camera.projection, camera.azimuth, …")
           .refers("camera"),
       Field("lights", FieldKind::objects, "directional lights (default: key, fill and front)")
           .refers("light")
           .sized(0, 4),
       Field("ambient", FieldKind::scalar, "the ambient light").defaults("0.35"),
       Field("elements", FieldKind::objects, "what is drawn, in order")
           .refers("element")
           .sized(0, kMaxElements),
       Field("define", FieldKind::object,
             "named expressions and rotations, used by name in the elements, caption and readout")
           .refers("definitions"),
       Field("$schema", FieldKind::text,
             "this schema's address, for editors (e.g. \"rotviz-scene.schema.json\"); ignored")}};
  return t;
}

const FieldTable& parameter_fields() {
  static const FieldTable t = [] {
    std::vector<std::string> types;
    for (ParameterType type : parameter_types()) types.push_back(to_string(type));
    return FieldTable{
        "parameter",
        "a named, typed, documented value, set with --set NAME=VALUE and in the viewer",
        {Field("name", FieldKind::text, "the name expressions use").sized(1).needed(),
         Field("type", FieldKind::word, "angles are radians (--degrees reads degrees)")
             .one_of(types)
             .needed(),
         Field("default", FieldKind::any,
               "the value: a number or constant expression, true/false, [x, y, z] or a choice")
             .needed(),
         Field("description", FieldKind::text, "shown by `rotviz describe` and the viewer"),
         Field("min", FieldKind::scalar, "the smallest value allowed (a constant)"),
         Field("max", FieldKind::scalar, "the largest value allowed (a constant)"),
         Field("choices", FieldKind::strings, "a choice parameter's values").sized(1, kMaxChoices)}};
  }();
  return t;
}

const FieldTable& camera_fields() {
  static const FieldTable t{
      "camera",
      "the defaults of the standard camera parameters (constants)",
      {Field("projection", FieldKind::word, "perspective, or orthographic for textbook views")
           .one_of({"perspective", "orthographic"})
           .defaults("perspective"),
       Field("azimuth", FieldKind::scalar,
             "camera angle about the world z axis, from +x towards +y")
           .defaults("35 * deg"),
       Field("elevation", FieldKind::scalar, "camera angle above the xy plane")
           .defaults("25 * deg")
           .between(-1.55, 1.55),
       Field("distance", FieldKind::scalar, "distance from the target to the camera")
           .defaults("6")
           .between(0.1, 1000.0),
       Field("fov", FieldKind::scalar,
             "vertical field of view (orthographic views frame the same height at the target)")
           .defaults("30 * deg")
           .between(0.01, 3.0),
       Field("target", FieldKind::vector, "the point the camera looks at").defaults("[0, 0, 0]")}};
  return t;
}

const FieldTable& table_fields() {
  static const FieldTable t{
      "table",
      "a table of strings, every row as long as the header",
      {Field("columns", FieldKind::strings, "the header").sized(1, kMaxTableCells).needed(),
       Field("rows", FieldKind::string_rows, "the rows").sized(1, kMaxTableCells).needed()}};
  return t;
}

const FieldTable& light_fields() {
  static const FieldTable t{
      "light",
      "a directional light (a constant direction towards the light)",
      {Field("direction", FieldKind::vector, "towards the light, in world coordinates").needed(),
       Field("intensity", FieldKind::scalar, "its strength").defaults("1")}};
  return t;
}

namespace {

using nlohmann::json;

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
  std::string allowed;
  for (ParameterType t : parameter_types()) {
    if (s == to_string(t)) return t;
    allowed += std::string(allowed.empty() ? "" : ", ") + to_string(t);
  }
  throw SceneError(where + ".type: unknown type '" + s + "' (allowed: " + allowed + ")");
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
  const FieldTable& t = parameter_fields();
  t.check_keys(j, where);
  ParameterSpec p;
  p.name = string_field(j, "name", where, "");
  if (p.name.empty()) throw SceneError(where + ": a parameter needs a non-empty \"name\"");
  const std::string here = where + " ('" + p.name + "')";
  p.type = parse_type(string_field(j, "type", here, ""), here);
  p.description = string_field(j, "description", here, "");
  if (j.contains("min")) p.min = parse_expression(j["min"], here + ".min").scalar(nullptr);
  if (j.contains("max")) p.max = parse_expression(j["max"], here + ".max").scalar(nullptr);
  if (j.contains("choices")) {
    const json& choices = bounded_list(j, "choices", t.field("choices").limit, here);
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

// An element type's table: "type" and "visible", then its own fields.
FieldTable element_table(const std::string& type, const std::string& description,
                         std::vector<Field> fields) {
  fields.insert(fields.begin(), {element_type_field(type), element_visible_field()});
  return {type, description, std::move(fields)};
}

Field label_field(const char* where) {
  return Field("label", FieldKind::text, std::string("text drawn ") + where +
                                             ", with {expression} fields");
}

const FieldTable& frame_fields() {
  static const FieldTable t = element_table(
      "frame", "three arrows x, y, z (red, green, blue) for the columns of R, from the origin",
      {Field("rotation", FieldKind::rotation, "R, body → world").defaults("identity"),
       Field("origin", FieldKind::vector, "where the arrows start").defaults("[0, 0, 0]"),
       Field("scale", FieldKind::scalar, "the arrows' length").defaults("1"),
       Field("style", FieldKind::word, "\"world\": muted and thin; \"body\": saturated")
           .one_of({"body", "world"})
           .defaults("body"),
       Field("labels", FieldKind::texts, "the texts at the x, y and z tips, e.g. x′ y′ z′")
           .sized(3)});
  return t;
}

const FieldTable& arrow_fields() {
  static const FieldTable t = element_table(
      "arrow", "an arrow from one point to another",
      {Field("from", FieldKind::vector, "the tail").defaults("[0, 0, 0]"),
       Field("to", FieldKind::vector, "the tip").needed(),
       Field("radius", FieldKind::scalar, "the shaft's radius").defaults("0.02"),
       Field("color", FieldKind::color, "the colour").defaults("neutral"),
       label_field("at the tip")});
  return t;
}

const FieldTable& axis_fields() {
  static const FieldTable t = element_table(
      "axis", "a rotation axis: a thin line through a point along ±direction, headed at +",
      {Field("direction", FieldKind::vector, "the axis direction (non-zero)").needed(),
       Field("through", FieldKind::vector, "a point of the line").defaults("[0, 0, 0]"),
       Field("length", FieldKind::scalar, "from the point to each end").defaults("1.5"),
       Field("color", FieldKind::color, "the colour").defaults("axis"),
       label_field("at the + end")});
  return t;
}

const FieldTable& sphere_fields() {
  static const FieldTable t = element_table(
      "sphere", "a ball, e.g. a point or an occluding unit sphere",
      {Field("center", FieldKind::vector, "its centre").defaults("[0, 0, 0]"),
       Field("radius", FieldKind::scalar, "its radius").defaults("0.05"),
       Field("color", FieldKind::color, "the colour").defaults("point"),
       Field("occluder", FieldKind::flag, "hides the back parts of `hidden` curves")
           .defaults("false"),
       label_field("beside it, away from the origin")});
  return t;
}

const FieldTable& tube_fields() {
  static const FieldTable t = element_table(
      "tube", "a polyline drawn as a tube",
      {Field("points", FieldKind::vectors, "the points, in order").sized(2, kMaxTubePoints).needed(),
       Field("radius", FieldKind::scalar, "the tube's radius").defaults("0.01"),
       Field("color", FieldKind::color, "the colour").defaults("neutral"),
       Field("hidden", FieldKind::flag, "faint and dashed where an occluder hides it")
           .defaults("false")});
  return t;
}

const FieldTable& trail_fields() {
  static const FieldTable t = element_table(
      "trail",
      "the path of R(τ) · point for τ from `from` to `to`, R's expressions seeing t = τ",
      {Field("rotation", FieldKind::rotation, "the animated rotation R").needed(),
       Field("point", FieldKind::vector, "the body point traced").needed(),
       Field("from", FieldKind::scalar, "the first τ").defaults("0"),
       Field("to", FieldKind::scalar, "the last τ").defaults("t"),
       Field("samples", FieldKind::scalar, "points along the path")
           .defaults("128")
           .between(2, kMaxTrailSamples),
       Field("radius", FieldKind::scalar, "the tube's radius").defaults("0.012"),
       Field("color", FieldKind::color, "the colour").defaults("neutral"),
       Field("hidden", FieldKind::flag, "faint and dashed where an occluder hides it")
           .defaults("false"),
       label_field("at the middle of the drawn part")});
  return t;
}

const FieldTable& ring_fields() {
  static const FieldTable t = element_table(
      "ring", "a circle drawn as a tube",
      {Field("center", FieldKind::vector, "its centre").defaults("[0, 0, 0]"),
       Field("normal", FieldKind::vector, "the normal of its plane").defaults("[0, 0, 1]"),
       Field("radius", FieldKind::scalar, "its radius").defaults("1"),
       Field("thickness", FieldKind::scalar, "the tube's radius").defaults("0.02"),
       Field("color", FieldKind::color, "the colour").defaults("neutral"),
       label_field("on the ring, at its highest point")});
  return t;
}

const FieldTable& patch_fields() {
  static const FieldTable t = element_table(
      "patch", "a band of a sphere about `pole` between polar angles θ0 and θ1: a chart's domain",
      {Field("center", FieldKind::vector, "the sphere's centre").defaults("[0, 0, 0]"),
       Field("pole", FieldKind::vector, "the band's axis").defaults("[0, 0, 1]"),
       Field("radius", FieldKind::scalar, "the sphere's radius").defaults("1"),
       Field("theta", FieldKind::scalars, "[θ0, θ1], 0 ≤ θ0 < θ1 ≤ π").sized(2).defaults(
           "[0, \"pi\"]"),
       Field("color", FieldKind::color, "the colour").defaults("neutral")});
  return t;
}

const FieldTable& label_fields() {
  static const FieldTable t = element_table(
      "label", "text alone at a point",
      {Field("at", FieldKind::vector, "the anchor").needed(),
       Field("away", FieldKind::vector, "the direction the text is pushed to (0: centred)")
           .defaults("[0, 0, 0]"),
       Field("text", FieldKind::text, "the text, with {expression} fields").needed(),
       Field("color", FieldKind::color, "the colour").defaults("neutral")});
  return t;
}

// An optional boolean field of a table: its default when absent.
bool table_flag(const FieldTable& t, const json& j, const char* key, const std::string& where) {
  return j.contains(key) ? flag(j, key, where) : t.field(key).fallback == std::string("true");
}

Element parse_element(const json& j, const std::string& where, const RotationLookup& rotations) {
  Element e;
  e.where = where;
  const std::string type = string_field(j, "type", where, "");
  if (j.contains("visible")) e.visible = parse_expression(j["visible"], where + ".visible");
  if (type == "frame") {
    const FieldTable& t = frame_fields();
    t.check_keys(j, where);
    FrameElement f;
    parse_texts(j, "labels", f.labels, "the x, y and z arrows", where);
    if (j.contains("rotation")) {
      f.rotation = RotationSpec::parse(j["rotation"], where + ".rotation", rotations);
    }
    f.origin = t.expression(j, "origin", where);
    f.scale = t.expression(j, "scale", where);
    const std::string style = string_field(j, "style", where, *t.field("style").fallback);
    if (style != "body" && style != "world") {
      throw SceneError(where + ".style: expected \"body\" or \"world\", got '" + style + "'");
    }
    f.world = style == "world";
    e.shape = f;
  } else if (type == "arrow") {
    const FieldTable& t = arrow_fields();
    t.check_keys(j, where);
    e.shape = ArrowElement{t.expression(j, "from", where), t.expression(j, "to", where),
                           t.expression(j, "radius", where), t.color(j, "color", where),
                           text_field(j, "label", where)};
  } else if (type == "axis") {
    const FieldTable& t = axis_fields();
    t.check_keys(j, where);
    e.shape = AxisElement{t.expression(j, "direction", where), t.expression(j, "through", where),
                          t.expression(j, "length", where), t.color(j, "color", where),
                          text_field(j, "label", where)};
  } else if (type == "sphere") {
    const FieldTable& t = sphere_fields();
    t.check_keys(j, where);
    e.shape = SphereElement{t.expression(j, "center", where), t.expression(j, "radius", where),
                            t.color(j, "color", where), table_flag(t, j, "occluder", where),
                            text_field(j, "label", where)};
  } else if (type == "tube") {
    const FieldTable& t = tube_fields();
    t.check_keys(j, where);
    TubeElement tube;
    tube.hidden = table_flag(t, j, "hidden", where);
    require(j, "points", where);
    const json& pts = bounded_list(j, "points", t.field("points").limit, where);
    if (pts.size() < t.field("points").count) {
      throw SceneError(where + ".points: expected at least 2 points");
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      tube.points.push_back(parse_expression(pts[i], where + ".points[" + std::to_string(i) + "]"));
    }
    tube.radius = t.expression(j, "radius", where);
    tube.color = t.color(j, "color", where);
    e.shape = tube;
  } else if (type == "trail") {
    const FieldTable& t = trail_fields();
    t.check_keys(j, where);
    TrailElement trail;
    trail.label = text_field(j, "label", where);
    trail.hidden = table_flag(t, j, "hidden", where);
    trail.rotation =
        RotationSpec::parse(require(j, "rotation", where), where + ".rotation", rotations);
    trail.point = t.expression(j, "point", where);
    trail.from = t.expression(j, "from", where);
    trail.to = t.expression(j, "to", where);
    trail.samples = t.expression(j, "samples", where);
    trail.radius = t.expression(j, "radius", where);
    trail.color = t.color(j, "color", where);
    e.shape = trail;
  } else if (type == "ring") {
    const FieldTable& t = ring_fields();
    t.check_keys(j, where);
    e.shape = RingElement{t.expression(j, "center", where),    t.expression(j, "normal", where),
                          t.expression(j, "radius", where),    t.expression(j, "thickness", where),
                          t.color(j, "color", where),          text_field(j, "label", where)};
  } else if (type == "gimbal") {
    e.shape = parse_gimbal(j, where, rotations);
  } else if (type == "sphere_grid") {
    e.shape = parse_sphere_grid(j, where);
  } else if (type == "orbit") {
    e.shape = parse_orbit(j, where);
  } else if (type == "quaternion_path") {
    e.shape = parse_quaternion_path(j, where, rotations);
  } else if (type == "patch") {
    const FieldTable& t = patch_fields();
    t.check_keys(j, where);
    const json theta = j.contains("theta")
                           ? j["theta"]
                           : parse_json_text(*t.field("theta").fallback, where + ".theta");
    const auto range = parse_expressions(theta, 2, where + ".theta");
    e.shape = PatchElement{t.expression(j, "center", where), t.expression(j, "pole", where),
                           t.expression(j, "radius", where), range[0],
                           range[1],                        t.color(j, "color", where)};
  } else if (type == "label") {
    const FieldTable& t = label_fields();
    t.check_keys(j, where);
    if (!j.contains("text")) throw SceneError(where + ": a label needs \"text\"");
    e.shape = LabelElement{t.expression(j, "at", where), t.expression(j, "away", where),
                           text_field(j, "text", where), t.color(j, "color", where)};
  } else {
    std::string types;
    for (const FieldTable* t : element_tables()) types += (types.empty() ? "" : ", ") + t->name;
    throw SceneError(where + ".type: unknown element type '" + type + "' (allowed: " + types +
                     ")");
  }
  return e;
}

// {"columns": [..], "rows": [[..], ..]}: strings, every row as long as the header.
Table parse_table(const json& j, const std::string& where) {
  table_fields().check_keys(j, where);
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
  const FieldTable& t = camera_fields();
  if (!j.is_null()) t.check_keys(j, where);
  const json empty = json::object();
  const json& c = j.is_null() ? empty : j;
  const std::string projection =
      string_field(c, "projection", where, *t.field("projection").fallback);
  auto constant = [&](const char* key) {
    return constant_scalar(c, key, t.field(key).fallback->c_str(), where);
  };
  auto range = [&](const char* key) {
    return std::make_pair(t.field(key).minimum, t.field(key).maximum);
  };
  auto add = [&](ParameterSpec p) {
    add_reserved(d, std::move(p), "every scene has it; set its default in \"camera\"");
  };
  // Each standard camera parameter: the table's description, range and default.
  auto parameter = [&](const char* key, ParameterType type, ParameterValue value) {
    const Field& f = t.field(key);
    add({std::string("camera.") + key, type, std::move(value), f.description, range(key).first,
         range(key).second, f.words});
  };
  parameter("projection", ParameterType::choice, projection);
  parameter("azimuth", ParameterType::angle, constant("azimuth"));
  parameter("elevation", ParameterType::angle, constant("elevation"));
  parameter("distance", ParameterType::number, constant("distance"));
  parameter("fov", ParameterType::angle, constant("fov"));
  parameter("target", ParameterType::vec3,
            constant_vector(t.expression(c, "target", where), where + ".target"));
}

}  // namespace

std::vector<const FieldTable*> element_tables() {
  return {&frame_fields(),       &arrow_fields(),  &axis_fields(),  &sphere_fields(),
          &tube_fields(),        &trail_fields(),  &ring_fields(),  &gimbal_fields(),
          &sphere_grid_fields(), &orbit_fields(),  &patch_fields(), &quaternion_path_fields(),
          &label_fields()};
}

std::vector<const FieldTable*> object_tables() {
  return {&camera_fields(),         &timeline_fields(),   &parameter_track_fields(),
          &rotation_track_fields(), &readout_fields(),    &table_fields(),
          &light_fields(),          &axis_angle_fields(), &euler_fields(),
          &slerp_fields(),          &data_track_fields()};
}

SceneDescription parse_scene(const std::string& json_text, const std::string& origin,
                             const DataFiles& files) {
  if (json_text.size() > kMaxSceneFileBytes) {  // before any parsing or allocation
    throw SceneError(origin + ": " + std::to_string(json_text.size()) +
                     " bytes of scene JSON; the limit is " + std::to_string(kMaxSceneFileBytes));
  }
  const json j = parse_json_text(json_text, origin);
  const FieldTable& fields = scene_fields();
  fields.check_keys(j, origin);
  string_field(j, "$schema", origin, "");  // for editors; any address is accepted
  SceneDescription d;
  d.source = json_text;
  d.name = scene_name(j, origin);
  d.title = bounded_text(j, "title", origin);
  d.caption = text_field(j, "caption", origin);
  if (j.contains("table")) d.table = parse_table(j["table"], origin + ".table");
  d.description = bounded_text(j, "description", origin);

  std::set<std::string> names;
  const json& parameters =
      bounded_list(j, "parameters", fields.field("parameters").limit, origin);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    ParameterSpec p =
        parse_parameter(parameters[i], origin + ".parameters[" + std::to_string(i) + "]");
    if (!names.insert(p.name).second) {
      throw SceneError(origin + ": parameter '" + p.name + "' is declared twice");
    }
    d.parameters.push_back(std::move(p));
  }
  parse_camera(j.value("camera", json()), d);
  add_reserved(d, {"labels", ParameterType::boolean, table_flag(fields, j, "labels", origin),
                   fields.field("labels").description, {}, {}, {}},
               "every scene has it");
  add_reserved(d, {"title", ParameterType::boolean, table_flag(fields, j, "show_title", origin),
                   fields.field("show_title").description, {}, {}, {}},
               "every scene has it");
  if (j.contains("define")) {
    d.definitions = parse_definitions(j["define"], origin + ".define", d.parameters);
  }
  const RotationLookup rotations = d.definitions.lookup();
  if (j.contains("readout")) {
    d.readout = parse_readout(j["readout"], origin + ".readout", rotations);
    add_reserved(d, {"readout", ParameterType::boolean, d.readout->show,
                     "draw the rotation in all five coordinate systems (matrix, Euler angles, "
                     "axis-angle, rotation vector, quaternion)", {}, {}, {}},
                 "a scene with a \"readout\" block has it");
  }

  if (j.contains("timeline")) {
    d.timeline = parse_timeline(j["timeline"], origin + ".timeline", d.parameters, files);
  }
  if (j.contains("lights")) {
    if (!j["lights"].is_array() || j["lights"].size() > fields.field("lights").limit) {
      throw SceneError(origin + ".lights: expected a list of at most 4 lights");
    }
    for (std::size_t i = 0; i < j["lights"].size(); ++i) {
      const std::string where = origin + ".lights[" + std::to_string(i) + "]";
      const json& l = j["lights"][i];
      const FieldTable& light = light_fields();
      light.check_keys(l, where);
      d.lights.push_back({constant_vector(parse_expression(require(l, "direction", where), where),
                                          where + ".direction"),
                          constant_scalar(l, "intensity", light.field("intensity").fallback->c_str(),
                                          where)});
    }
  } else {
    // Key light from the upper left, a soft fill from the right, a little light from the front.
    d.lights = {{{-0.45, 0.65, 0.62}, 0.75}, {{0.7, 0.05, 0.7}, 0.25}, {{0.0, -0.3, 1.0}, 0.12}};
  }
  if (j.contains("ambient")) {
    d.ambient = constant_scalar(j, "ambient", fields.field("ambient").fallback->c_str(), origin);
  }
  const json& elements = bounded_list(j, "elements", fields.field("elements").limit, origin);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    d.elements.push_back(
        parse_element(elements[i], origin + ".elements[" + std::to_string(i) + "]", rotations));
  }
  return d;
}

}  // namespace rotviz::scene
