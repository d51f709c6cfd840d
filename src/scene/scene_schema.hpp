#pragma once
// The JSON Schema (draft 2020-12) of the scene format, written from the tables the parsers read
// (field_table.hpp): every top-level key, parameter type, timeline track, rotation form and
// element type with its fields, defaults, ranges and descriptions. `rotviz schema` prints it;
// docs/rotviz-scene.schema.json is a copy that a test keeps equal to it.
#include <nlohmann/json.hpp>

namespace rotviz::scene {

/// The schema as a JSON document.
nlohmann::json scene_schema();

}  // namespace rotviz::scene
