#pragma once
// Which columns of a CSV log (by header name) or a .npy array (by index from 0) hold the time,
// the rotation and the position: the --columns JSON of docs/recorded-orientations.md.
//   {"time": "t", "quat": ["qw", "qx", "qy", "qz"]}       the columns of w, x, y, z, in that order
//   {"euler": {"columns": ["yaw", "pitch", "roll"], "sequence": "ZYX", "unit": "deg"}}
//   {"matrix": [9 columns, row-major]}   {"rotvec": [3 columns, radians]}
// plus optional "time" and "position": [3 columns]; exactly one rotation key.
#include "so3/euler.hpp"
#include "so3/quaternion.hpp"

#include <string>
#include <vector>

namespace rotviz::scene::log {

struct ColumnSpec {
  enum class Rotation { Quat, Euler, Matrix, Rotvec };
  Rotation kind = Rotation::Quat;
  /// A column: its header name (CSV) or its index (npy).
  struct Column {
    std::string name;
    std::size_t index = 0;
  };
  bool has_time = false;
  Column time;
  std::vector<Column> rotation;  ///< 4 (w, x, y, z), 3 (Euler angles in letter order), 9, 3
  std::vector<Column> position;  ///< empty or 3
  so3::Sequence sequence;        ///< for Euler
  bool degrees = false;          ///< for Euler: angles in degrees
};

/// Parses the spec (depth-limited, via parse_json_text). `indices`: columns are integers >= 0
/// (npy), else non-empty strings (CSV). Throws SceneError starting "--columns: ".
ColumnSpec parse_column_spec(const std::string& json, bool indices);

/// The rotation of one row: `v` holds the values of spec.rotation's columns in the spec's order.
/// Quaternion and matrix within the tolerances of log_reader.hpp (else refused naming the row).
so3::Quaternion rotation_of(const ColumnSpec& spec, const double* v, const std::string& file,
                            long line, const char* place);

}  // namespace rotviz::scene::log
