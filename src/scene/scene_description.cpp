#include "scene/scene_description.hpp"

#include "scene/definitions.hpp"
#include "scene/did_you_mean.hpp"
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
      "a rotviz scene: parameters, a timeline, a camera and the elements drawn "
      "(docs/scene-format.md)",
      {Field("name", FieldKind::text,
             "the scene's name, also the default output file renders/NAME.png")
           .sized(1, kMaxNameLength)
           .matching("^[A-Za-z0-9_-][A-Za-z0-9_.-]*$",
                     "1 to " + std::to_string(kMaxNameLength) +
                         " of the characters A-Z a-z 0-9 - _ ., not starting with '.'")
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
       Field("table", FieldKind::object, "a table of text drawn beside the figure").refers("table"),
       Field("labels", FieldKind::flag, "draw the text labels of axes, vectors, points and angles")
           .defaults("true"),
       Field("show_title", FieldKind::flag,
             "draw the scene's title at the top and its caption at the bottom")
           .defaults("true"),
       Field("timeline", FieldKind::object, "frames, rate and keyframed tracks").refers("timeline"),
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

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A message about a value, preceded by the value as the file wrote it when that was an
// expression ("'400 * deg': parameter 'a' = 6.98132 (400°) is outside …"), so the reader sees
// the units they used.
std::string as_written(const json& value, const std::string& message) {
  if (!value.is_string()) return message;
  return "'" + printable_text(value.get<std::string>(), kQuotedChars) + "': " + message;
}

Eigen::Vector3d constant_vector(const Expression& e, const std::string& where) {
  try {
    return e.vector(nullptr);
  } catch (const SceneError& err) {
    throw placed(where, err);
  }
}

// A parameter's "default", read as its "type" says.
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
    if (std::string(e.what()).rfind(where, 0) == 0) throw;
    throw SceneError(where + ": " + e.what());
  }
}

// A constant bound or default of a parameter, kept with the text the file wrote for messages.
double parameter_constant(const json& j, const std::string& where) {
  try {
    return parse_expression(j, where).scalar(nullptr);
  } catch (const SceneError& e) {
    if (std::string(e.what()).rfind(where, 0) == 0) throw;
    throw SceneError(where + ": " + e.what());
  }
}

ParameterSpec parse_parameter(const json& j, const std::string& where) {
  const FieldTable& t = parameter_fields();
  t.check(j, where);
  ParameterSpec p;
  p.name = t.string(j, "name");
  p.type =
      *std::find_if(parameter_types().begin(), parameter_types().end(),
                    [&](ParameterType type) { return t.string(j, "type") == to_string(type); });
  p.description = t.string(j, "description");
  if (j.contains("min")) p.min = parameter_constant(j["min"], where + ".min");
  if (j.contains("max")) p.max = parameter_constant(j["max"], where + ".max");
  if (j.contains("choices")) {
    for (const json& c : j["choices"]) p.choices.push_back(c.get<std::string>());
  }
  // A rule between two fields' values that the table does not state (the schema does).
  if (p.type == ParameterType::choice && p.choices.empty()) {
    throw SceneError(where + ": a choice parameter needs \"choices\"");
  }
  const std::string here = where + ".default";
  p.default_value = json_value(p, j["default"], here);
  try {
    check_value(p, p.default_value);
  } catch (const SceneError& e) {
    throw SceneError(here + ": " + as_written(j["default"], e.what()));
  }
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

using Shape = decltype(Element::shape);

// One element type: its table, and the reader of an object that passed the table's check.
struct ElementType {
  const FieldTable& (*fields)();
  Shape (*parse)(const FieldTable& t, const json& j, const std::string& where,
                 const RotationLookup& rotations);
};

const std::vector<ElementType>& element_types() {
  static const std::vector<ElementType> types = {
      {frame_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup& rotations) -> Shape {
         FrameElement f;
         t.texts(j, "labels", f.labels, where);
         if (j.contains("rotation")) {
           f.rotation = RotationSpec::parse(j["rotation"], where + ".rotation", rotations);
         }
         f.origin = t.expression(j, "origin", where);
         f.scale = t.expression(j, "scale", where);
         f.world = t.string(j, "style") == "world";
         return f;
       }},
      {arrow_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         return ArrowElement{t.expression(j, "from", where), t.expression(j, "to", where),
                             t.expression(j, "radius", where), t.color(j, "color", where),
                             t.text(j, "label", where)};
       }},
      {axis_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         return AxisElement{t.expression(j, "direction", where), t.expression(j, "through", where),
                            t.expression(j, "length", where), t.color(j, "color", where),
                            t.text(j, "label", where)};
       }},
      {sphere_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         return SphereElement{t.expression(j, "center", where), t.expression(j, "radius", where),
                              t.color(j, "color", where), t.flag(j, "occluder"),
                              t.text(j, "label", where)};
       }},
      {tube_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         TubeElement tube;
         tube.hidden = t.flag(j, "hidden");
         tube.points = t.expressions(j, "points", where);
         tube.radius = t.expression(j, "radius", where);
         tube.color = t.color(j, "color", where);
         return tube;
       }},
      {trail_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup& rotations) -> Shape {
         TrailElement trail;
         trail.label = t.text(j, "label", where);
         trail.hidden = t.flag(j, "hidden");
         trail.rotation = RotationSpec::parse(j["rotation"], where + ".rotation", rotations);
         trail.point = t.expression(j, "point", where);
         trail.from = t.expression(j, "from", where);
         trail.to = t.expression(j, "to", where);
         trail.samples = t.expression(j, "samples", where);
         trail.radius = t.expression(j, "radius", where);
         trail.color = t.color(j, "color", where);
         return trail;
       }},
      {ring_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         return RingElement{t.expression(j, "center", where), t.expression(j, "normal", where),
                            t.expression(j, "radius", where), t.expression(j, "thickness", where),
                            t.color(j, "color", where),       t.text(j, "label", where)};
       }},
      {gimbal_fields,
       [](const FieldTable&, const json& j, const std::string& where,
          const RotationLookup& rotations) -> Shape { return parse_gimbal(j, where, rotations); }},
      {sphere_grid_fields,
       [](const FieldTable&, const json& j, const std::string& where,
          const RotationLookup&) -> Shape { return parse_sphere_grid(j, where); }},
      {orbit_fields,
       [](const FieldTable&, const json& j, const std::string& where,
          const RotationLookup&) -> Shape { return parse_orbit(j, where); }},
      {patch_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         const std::vector<Expression> range = t.expressions(j, "theta", where);
         return PatchElement{t.expression(j, "center", where),
                             t.expression(j, "pole", where),
                             t.expression(j, "radius", where),
                             range[0],
                             range[1],
                             t.color(j, "color", where)};
       }},
      {quaternion_path_fields,
       [](const FieldTable&, const json& j, const std::string& where,
          const RotationLookup& rotations) -> Shape {
         return parse_quaternion_path(j, where, rotations);
       }},
      {label_fields,
       [](const FieldTable& t, const json& j, const std::string& where,
          const RotationLookup&) -> Shape {
         return LabelElement{t.expression(j, "at", where), t.expression(j, "away", where),
                             t.text(j, "text", where), t.color(j, "color", where)};
       }},
  };
  return types;
}

// An element: its "type" chooses the table that checks it and the reader that reads it.
Element parse_element(const json& j, const std::string& where, const RotationLookup& rotations) {
  if (!j.is_object()) throw SceneError(where + ": expected an object");
  std::vector<std::string> names;
  for (const ElementType& type : element_types()) names.push_back(type.fields().name);
  const auto it = j.find("type");
  if (it == j.end()) {
    throw SceneError(where + ": missing key 'type' (one of " + join(names) + ")");
  }
  const std::string type = it->is_string() ? it->get<std::string>() : it->dump();
  const auto chosen = std::find(names.begin(), names.end(), type);
  if (!it->is_string() || chosen == names.end()) {
    throw SceneError(where + ".type: unknown element type '" + printable_text(type, kQuotedChars) +
                     "'" + did_you_mean(type, names) + " (allowed: " + join(names) + ")");
  }
  const ElementType& kind = element_types()[static_cast<std::size_t>(chosen - names.begin())];
  const FieldTable& t = kind.fields();
  t.check(j, where);
  Element e;
  e.where = where;
  e.visible = t.expression(j, "visible", where);
  e.shape = kind.parse(t, j, where, rotations);
  return e;
}

// {"columns": [..], "rows": [[..], ..]}: strings (by the table), every row as long as the header.
Table parse_table(const json& j, const std::string& where) {
  table_fields().check(j, where);
  const auto strings = [](const json& a) {
    std::vector<std::string> out;
    for (const json& c : a) out.push_back(c.get<std::string>());
    return out;
  };
  Table t;
  t.header = strings(j["columns"]);
  const json& rows = j["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    t.rows.push_back(strings(rows[i]));
    if (t.rows.back().size() != t.header.size()) {
      throw SceneError(where + ".rows[" + std::to_string(i) +
                       "]: " + std::to_string(t.rows.back().size()) + " cells for " +
                       std::to_string(t.header.size()) + " columns");
    }
  }
  return t;
}

// A parameter every scene has; a scene may not declare one of the same name. `where` is the
// place of the value that set its default, for a default outside its range.
void add_reserved(SceneDescription& d, ParameterSpec p, const char* hint, const std::string& where,
                  const json* written = nullptr) {
  for (const ParameterSpec& q : d.parameters) {
    if (q.name == p.name) {
      throw SceneError(where + ": parameter '" + p.name + "' is reserved (" + hint + ")");
    }
  }
  try {
    check_value(p, p.default_value);
  } catch (const SceneError& e) {
    throw SceneError(where + ": " + (written ? as_written(*written, e.what()) : e.what()));
  }
  d.parameters.push_back(std::move(p));
}

// The camera block's values become the defaults of the standard camera parameters.
void parse_camera(const json& j, const std::string& origin, SceneDescription& d) {
  const std::string where = origin + ".camera";
  const FieldTable& t = camera_fields();
  if (!j.is_null()) t.check(j, where);
  const json empty = json::object();
  const json& c = j.is_null() ? empty : j;
  // Each standard camera parameter: the table's description, range and default.
  auto parameter = [&](const char* key, ParameterType type, ParameterValue value) {
    const Field& f = t.field(key);
    const auto it = c.find(key);
    add_reserved(d,
                 {std::string("camera.") + key, type, std::move(value), f.description, f.minimum,
                  f.maximum, f.words},
                 "every scene has it; set its default in \"camera\"",
                 it == c.end() ? where : where + "." + key, it == c.end() ? nullptr : &*it);
  };
  auto constant = [&](const char* key) {
    return constant_scalar(c, key, t.field(key).fallback->c_str(), where);
  };
  parameter("projection", ParameterType::choice, t.string(c, "projection"));
  parameter("azimuth", ParameterType::angle, constant("azimuth"));
  parameter("elevation", ParameterType::angle, constant("elevation"));
  parameter("distance", ParameterType::number, constant("distance"));
  parameter("fov", ParameterType::angle, constant("fov"));
  parameter("target", ParameterType::vec3,
            constant_vector(t.expression(c, "target", where), where + ".target"));
}

}  // namespace

std::vector<const FieldTable*> element_tables() {
  std::vector<const FieldTable*> out;
  for (const ElementType& type : element_types()) out.push_back(&type.fields());
  return out;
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
  fields.check(j, origin);  // "$schema" is for editors: any address is accepted
  SceneDescription d;
  d.origin = origin;
  d.source = json_text;
  d.name = fields.string(j, "name");
  d.title = fields.string(j, "title");
  d.caption = fields.text(j, "caption", origin);
  if (j.contains("table")) d.table = parse_table(j["table"], origin + ".table");
  d.description = fields.string(j, "description");

  std::set<std::string> names;
  const json parameters = j.value("parameters", json::array());
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const std::string where = origin + ".parameters[" + std::to_string(i) + "]";
    ParameterSpec p = parse_parameter(parameters[i], where);
    if (!names.insert(p.name).second) {
      throw SceneError(where + ".name: parameter '" + p.name + "' is declared twice");
    }
    d.parameters.push_back(std::move(p));
  }
  parse_camera(j.value("camera", json()), origin, d);
  add_reserved(d,
               {"labels",
                ParameterType::boolean,
                fields.flag(j, "labels"),
                fields.field("labels").description,
                {},
                {},
                {}},
               "every scene has it", origin + ".parameters");
  add_reserved(d,
               {"title",
                ParameterType::boolean,
                fields.flag(j, "show_title"),
                fields.field("show_title").description,
                {},
                {},
                {}},
               "every scene has it", origin + ".parameters");
  if (j.contains("define")) {
    d.definitions = parse_definitions(j["define"], origin + ".define", d.parameters);
  }
  const RotationLookup rotations = d.definitions.lookup();
  if (j.contains("readout")) {
    d.readout = parse_readout(j["readout"], origin + ".readout", rotations);
    add_reserved(d,
                 {"readout",
                  ParameterType::boolean,
                  d.readout->show,
                  "draw the rotation in all five coordinate systems (matrix, Euler angles, "
                  "axis-angle, rotation vector, quaternion)",
                  {},
                  {},
                  {}},
                 "a scene with a \"readout\" block has it", origin + ".parameters");
  }

  if (j.contains("timeline")) {
    d.timeline = parse_timeline(j["timeline"], origin + ".timeline", d.parameters, files);
  }
  if (j.contains("lights")) {
    for (std::size_t i = 0; i < j["lights"].size(); ++i) {
      const std::string where = origin + ".lights[" + std::to_string(i) + "]";
      const json& l = j["lights"][i];
      const FieldTable& light = light_fields();
      light.check(l, where);
      d.lights.push_back(
          {constant_vector(light.expression(l, "direction", where), where + ".direction"),
           constant_scalar(l, "intensity", light.field("intensity").fallback->c_str(), where)});
    }
  } else {
    // Key light from the upper left, a soft fill from the right, a little light from the front.
    d.lights = {{{-0.45, 0.65, 0.62}, 0.75}, {{0.7, 0.05, 0.7}, 0.25}, {{0.0, -0.3, 1.0}, 0.12}};
  }
  if (j.contains("ambient")) {
    d.ambient = constant_scalar(j, "ambient", fields.field("ambient").fallback->c_str(), origin);
  }
  const json elements = j.value("elements", json::array());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    d.elements.push_back(
        parse_element(elements[i], origin + ".elements[" + std::to_string(i) + "]", rotations));
  }
  return d;
}

}  // namespace rotviz::scene
