#include "scene/log_columns.hpp"

#include "scene/json_field.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"
#include "so3/error.hpp"

namespace rotviz::scene::log {

namespace {

using nlohmann::json;

ColumnSpec::Column column(const json& j, bool indices, const std::string& where) {
  ColumnSpec::Column c;
  if (indices) {
    if (!j.is_number_unsigned())
      throw SceneError("--columns: " + where + " must be a column index (an integer >= 0), got " +
                       j.dump());
    c.index = j.get<std::size_t>();
    c.name = std::to_string(c.index);
  } else {
    if (!j.is_string() || j.get<std::string>().empty())
      throw SceneError("--columns: " + where + " must be a column name (a non-empty string), got " +
                       j.dump());
    c.name = j.get<std::string>();
  }
  return c;
}

std::vector<ColumnSpec::Column> columns(const json& j, std::size_t n, bool indices,
                                        const std::string& where, const char* meaning) {
  if (!j.is_array() || j.size() != n)
    throw SceneError("--columns: " + where + " must list " + std::to_string(n) + " columns (" +
                     meaning + ")");
  std::vector<ColumnSpec::Column> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(column(j[k], indices, where + "[" + std::to_string(k) + "]"));
  return out;
}

}  // namespace

ColumnSpec parse_column_spec(const std::string& text, bool indices) {
  const json j = parse_json_text(text, "--columns");
  if (!j.is_object())
    throw SceneError(
        "--columns must be a JSON object such as {\"time\": \"t\", \"quat\": [\"qw\", "
        "\"qx\", \"qy\", \"qz\"]}");
  ColumnSpec spec;
  int rotations = 0;
  for (const auto& [key, value] : j.items()) {
    if (key == "time") {
      spec.has_time = true;
      spec.time = column(value, indices, "\"time\"");
    } else if (key == "position") {
      spec.position = columns(value, 3, indices, "\"position\"", "x, y, z");
    } else if (key == "quat") {
      spec.kind = ColumnSpec::Rotation::Quat;
      spec.rotation =
          columns(value, 4, indices, "\"quat\"", "the columns of w, x, y, z in that order");
      ++rotations;
    } else if (key == "matrix") {
      spec.kind = ColumnSpec::Rotation::Matrix;
      spec.rotation =
          columns(value, 9, indices, "\"matrix\"", "r11 r12 r13 r21 ... r33, row-major");
      ++rotations;
    } else if (key == "rotvec") {
      spec.kind = ColumnSpec::Rotation::Rotvec;
      spec.rotation = columns(value, 3, indices, "\"rotvec\"", "x, y, z in radians");
      ++rotations;
    } else if (key == "euler") {
      spec.kind = ColumnSpec::Rotation::Euler;
      ++rotations;
      check_keys(value, "--columns: \"euler\"", {"columns", "sequence", "unit"});
      spec.rotation = columns(require(value, "columns", "--columns: \"euler\""), 3, indices,
                              "\"euler\".columns", "the three angles in the order of the letters");
      const json& seq = require(value, "sequence", "--columns: \"euler\"");
      if (!seq.is_string())
        throw SceneError("--columns: \"euler\".sequence must be a string such as \"ZYX\"");
      try {
        spec.sequence = so3::parse_sequence(seq.get<std::string>());
      } catch (const so3::InputError& e) {
        throw SceneError(std::string("--columns: \"euler\".sequence: ") + e.what());
      }
      const json& unit = require(value, "unit", "--columns: \"euler\"");
      if (unit != "deg" && unit != "rad")
        throw SceneError("--columns: \"euler\".unit must be \"deg\" or \"rad\", got " +
                         unit.dump());
      spec.degrees = unit == "deg";
    } else {
      throw SceneError("--columns: unknown key \"" + printable_text(key, kQuotedChars) +
                       "\"; expected \"time\", \"position\" and one of \"quat\", \"euler\", "
                       "\"matrix\", \"rotvec\"");
    }
  }
  if (rotations != 1)
    throw SceneError(std::string("--columns: ") +
                     (rotations == 0 ? "no rotation; " : "more than one rotation; ") +
                     "give exactly one of \"quat\", \"euler\", \"matrix\", \"rotvec\"");
  return spec;
}

so3::Quaternion rotation_of(const ColumnSpec& spec, const double* v, const std::string& file,
                            long line, const char* place) {
  switch (spec.kind) {
    case ColumnSpec::Rotation::Quat:
      return quat(v[0], v[1], v[2], v[3], file, line, place);
    case ColumnSpec::Rotation::Matrix: {
      const double m[9] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
      return matrix(m, file, line, place);
    }
    case ColumnSpec::Rotation::Rotvec:
      return rotvec(v[0], v[1], v[2]);
    case ColumnSpec::Rotation::Euler: {
      // Division first, as convert's to_radians: 180 maps to pi exactly.
      const double s = spec.degrees ? so3::kPi : 1.0;
      const double d = spec.degrees ? 180.0 : 1.0;
      return euler(v[0] / d * s, v[1] / d * s, v[2] / d * s, spec.sequence);
    }
  }
  return {};
}

}  // namespace rotviz::scene::log
