#include "scene/scene_schema.hpp"

#include "scene/color.hpp"
#include "scene/definitions.hpp"
#include "scene/field_table.hpp"
#include "scene/json_field.hpp"
#include "scene/parameter.hpp"
#include "scene/readout.hpp"
#include "scene/rotation_spec.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error.hpp"
#include "scene/timeline.hpp"
#include "so3/euler.hpp"

namespace rotviz::scene {
namespace {

using nlohmann::json;

json def_ref(const std::string& name) {
  return {{"$ref", "#/$defs/" + name}};
}

json array_of(json items, std::size_t min_items, std::size_t max_items) {
  json a = {{"type", "array"}, {"items", std::move(items)}};
  if (min_items > 0) a["minItems"] = min_items;
  if (max_items > 0) a["maxItems"] = max_items;
  return a;
}

// A number with the field's range, or any expression string (whose value the parser checks
// when it evaluates it).
json ranged_scalar(const Field& f) {
  json number = {{"type", "number"}};
  if (f.minimum) number[f.exclusive_minimum ? "exclusiveMinimum" : "minimum"] = *f.minimum;
  if (f.maximum) number["maximum"] = *f.maximum;
  return {{"anyOf", {number, {{"type", "string"}}}}};
}

json kind_schema(FieldKind kind);

json field_schema(const Field& f) {
  json s;
  switch (f.kind) {
    case FieldKind::scalar:
      s = f.minimum || f.maximum ? ranged_scalar(f) : def_ref("scalar");
      break;
    case FieldKind::scalars:
      s = array_of(def_ref("scalar"), f.count, f.count);
      break;
    case FieldKind::vectors:
      s = array_of(def_ref("vector"), f.count, f.limit);
      break;
    case FieldKind::text:
      s = {{"type", "string"}};
      if (f.count > 0) s["minLength"] = f.count;
      if (f.limit > 0) s["maxLength"] = f.limit;
      if (!f.pattern.empty()) s["pattern"] = f.pattern;
      break;
    case FieldKind::texts:
      s = array_of({{"type", "string"}}, f.count, f.count);
      break;
    case FieldKind::strings:
      s = array_of({{"type", "string"}}, 1, f.limit);
      break;
    case FieldKind::string_rows:
      s = array_of(array_of({{"type", "string"}}, 1, f.limit), 0, f.limit);
      break;
    case FieldKind::word:
      s = {{"enum", f.words}};
      break;
    case FieldKind::keys: {
      const json key = {{"type", "array"},
                        {"prefixItems", {def_ref("scalar"), kind_schema(f.item)}},
                        {"items", false},
                        {"minItems", 2}};
      s = array_of(key, 1, f.limit);
      break;
    }
    case FieldKind::integer:
      s = {{"type", "integer"}};
      if (f.minimum) s["minimum"] = static_cast<long long>(*f.minimum);
      if (f.maximum) s["maximum"] = static_cast<long long>(*f.maximum);
      break;
    case FieldKind::object:
      s = def_ref(f.ref);
      break;
    case FieldKind::objects:
      s = array_of(def_ref(f.ref), 0, f.limit);
      break;
    default:
      s = kind_schema(f.kind);
  }
  // A $ref beside other keywords is fine in 2020-12; editors show the description.
  s["description"] = f.description;
  if (f.fallback) {
    // A fallback is JSON (a number, [x, y, z]) or an expression's text (kept as a string).
    try {
      s["default"] = parse_json_text(*f.fallback, f.key);
    } catch (const SceneError&) {
      s["default"] = *f.fallback;
    }
  }
  return s;
}

json kind_schema(FieldKind kind) {
  switch (kind) {
    case FieldKind::scalar:
      return def_ref("scalar");
    case FieldKind::vector:
      return def_ref("vector");
    case FieldKind::value:
      return def_ref("value");
    case FieldKind::setting:
      return {{"anyOf", {def_ref("value"), {{"type", "boolean"}}}}};
    case FieldKind::matrix:
      return array_of(array_of(def_ref("scalar"), 3, 3), 3, 3);
    case FieldKind::color:
      return def_ref("color");
    case FieldKind::flag:
      return {{"type", "boolean"}};
    case FieldKind::sequence:
      return def_ref("sequence");
    case FieldKind::rotation:
      return def_ref("rotation");
    case FieldKind::rotations:
      return array_of(def_ref("rotation"), 1, 0);
    case FieldKind::text:
      return {{"type", "string"}};
    default:
      return json::object();
  }
}

json required_of(const std::vector<std::string>& keys) {
  json r = json::array();
  for (const std::string& k : keys) r.push_back({{"required", {k}}});
  return r;
}

json object_schema(const FieldTable& t) {
  json properties = json::object();
  json required = json::array();
  for (const Field& f : t.fields) {
    properties[f.key] = field_schema(f);
    if (f.required) required.push_back(f.key);
  }
  json s = {{"type", "object"},
            {"description", t.description},
            {"properties", properties},
            {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  if (!t.exclusive.empty()) {
    if (t.exclusive_required) {
      s["oneOf"] = required_of(t.exclusive);
    } else {
      json pairs = json::array();
      for (std::size_t i = 0; i < t.exclusive.size(); ++i) {
        for (std::size_t k = i + 1; k < t.exclusive.size(); ++k) {
          pairs.push_back({{"required", {t.exclusive[i], t.exclusive[k]}}});
        }
      }
      s["not"] = {{"anyOf", pairs}};
    }
  }
  if (!t.dependent.empty()) {
    json d = json::object();
    for (const auto& [key, needs] : t.dependent) d[key] = {needs};
    s["dependentRequired"] = d;
  }
  return s;
}

// A parameter's "default" (and what its min and max mean) follows its "type".
json parameter_schema() {
  json s = object_schema(parameter_fields());
  json rules = json::array();
  for (ParameterType type : parameter_types()) {
    json value;
    switch (type) {
      case ParameterType::boolean:
        value = {{"type", "boolean"}};
        break;
      case ParameterType::choice:
        value = {{"type", "string"}};
        break;
      case ParameterType::vec3:
        value = def_ref("vector");
        break;
      default:
        value = def_ref("scalar");
    }
    json then = {{"properties", {{"default", value}}}};
    if (type == ParameterType::choice) then["required"] = {"choices"};
    rules.push_back(
        {{"if", {{"properties", {{"type", {{"const", to_string(type)}}}}}}}, {"then", then}});
  }
  s["allOf"] = rules;
  return s;
}

json rotation_schema() {
  json forms = json::array();
  forms.push_back({{"const", "identity"}, {"description", "the identity rotation"}});
  forms.push_back({{"type", "string"},
                   {"pattern", kDefinitionNamePattern},
                   {"not", {{"const", "identity"}}},
                   {"description", "the name of a rotation in the scene's \"define\""}});
  for (const Field& f : rotation_forms()) {
    forms.push_back({{"type", "object"},
                     {"description", f.description},
                     {"properties", {{f.key, field_schema(f)}}},
                     {"required", {f.key}},
                     {"additionalProperties", false}});
  }
  return {{"description",
           "a rotation: \"identity\", a defined rotation's name, or an object with one key"},
          {"anyOf", forms}};
}

json element_schema(const std::vector<const FieldTable*>& tables) {
  json types = json::array();
  json rules = json::array();
  for (const FieldTable* t : tables) {
    types.push_back(t->name);
    rules.push_back(
        {{"if", {{"properties", {{"type", {{"const", t->name}}}}}, {"required", {"type"}}}},
         {"then", def_ref("element." + t->name)}});
  }
  return {{"type", "object"},
          {"description", "one thing drawn; \"type\" says which, and its fields follow"},
          {"properties", {{"type", {{"enum", types}, {"description", "the element type"}}}}},
          {"required", {"type"}},
          {"allOf", rules}};
}

json definitions_schema() {
  return {{"type", "object"},
          {"description",
           "names for expressions (numbers, vectors) and rotations, used in the scene's "
           "expressions and rotations like parameters (docs/scene-format.md, \"Definitions\")"},
          {"propertyNames", {{"pattern", kDefinitionNamePattern}}},
          {"maxProperties", kMaxDefinitions},
          {"additionalProperties",
           {{"anyOf", {def_ref("value"), def_ref("rotation")}},
            {"description", "an expression, or a rotation (an object, see rotation)"}}}};
}

}  // namespace

json scene_schema() {
  json defs = json::object();
  defs["scalar"] = {{"type", {"number", "string"}},
                    {"description", "a number, or an expression string such as \"angle * t\""}};
  defs["vector"] = {
      {"description", "[x, y, z] of numbers or expression strings, or an expression string"},
      {"anyOf", {{{"type", "string"}}, array_of(def_ref("scalar"), 3, 3)}}};
  defs["value"] = {{"description", "a number, an expression string or [x, y, z]"},
                   {"anyOf", {{{"type", "number"}}, def_ref("vector")}}};
  defs["color"] = {{"description", "a colour name or \"#rrggbb\" / \"#rrggbbaa\""},
                   {"anyOf",
                    {{{"enum", color_names()}},
                     {{"type", "string"}, {"pattern", "^#([0-9A-Fa-f]{6}|[0-9A-Fa-f]{8})$"}}}}};
  std::vector<std::string> sequences(so3::all_sequence_names().begin(),
                                     so3::all_sequence_names().end());
  defs["sequence"] = {
      {"description",
       "an Euler sequence (uppercase intrinsic, lowercase extrinsic), or \"$name\" of a choice "
       "parameter holding one"},
      {"anyOf", {{{"enum", sequences}}, {{"type", "string"}, {"pattern", "^\\$."}}}}};
  defs["rotation"] = rotation_schema();
  defs["definitions"] = definitions_schema();
  defs["parameter"] = parameter_schema();
  defs["track"] = {{"description",
                    "a parameter track (it animates a value) or a rotation track "
                    "(it defines a named rotation)"},
                   {"anyOf", {def_ref("parameter_track"), def_ref("rotation_track")}}};
  for (const FieldTable* t : object_tables()) defs[t->name] = object_schema(*t);
  const std::vector<const FieldTable*> elements = element_tables();
  for (const FieldTable* t : elements) defs["element." + t->name] = object_schema(*t);
  defs["element"] = element_schema(elements);

  json s = object_schema(scene_fields());
  json out = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
              {"title", "rotviz scene"}};
  out.update(s);
  out["$defs"] = defs;
  return out;
}

}  // namespace rotviz::scene
