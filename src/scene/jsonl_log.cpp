// JSON Lines: one object a line, {"t": SECONDS, ROTATION} with ROTATION one of the shapes of
// `rotviz convert`'s input lines: "quat": [w, x, y, z] (scalar first), "matrix": [[r11, r12, r13],
// [r21, r22, r23], [r31, r32, r33]], "rotvec": [x, y, z] (radians), "euler": {"seq": "ZYX",
// "angles": [a, b, c]} (radians); optional "position": [x, y, z]; nothing else. Deliberately
// narrow: convert's own reader (src/app/convert) lives in the app layer and also takes "id",
// "axis_angle", "project" and --degrees, which a log does not need; this one parses each line with
// the scene layer's depth-limited parse_json_text and applies the log tolerances (a quaternion
// within 1e-2 of unit norm, not any non-zero one).
#include "scene/json_field.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"
#include "so3/error.hpp"

#include <cmath>

namespace rotviz::scene::log {

namespace {

using nlohmann::json;

void numbers(const json& j, std::size_t n, const std::string& key, double* out,
             const std::string& path, long line) {
  if (!j.is_array() || j.size() != n)
    fail(path, "line", line,
         "\"" + key + "\" must be an array of " + std::to_string(n) + " numbers");
  for (std::size_t k = 0; k < n; ++k) {
    if (!j[k].is_number())
      fail(path, "line", line, "\"" + key + "\"[" + std::to_string(k) + "] must be a number");
    out[k] = j[k].get<double>();
  }
}

}  // namespace

OrientationLog read_jsonl(const std::string& path, const LogOptions& opt) {
  LineReader lines(path, opt.open);
  Builder out(path, opt);
  std::string_view line;
  double t0 = 0.0;
  bool with_position = false;  // decided by the first sample: all have one, or none
  while (lines.next(line)) {
    if (blank(line)) continue;
    const long n = lines.number();
    const std::string where = path + ", line " + std::to_string(n);
    const json j = parse_json_text(std::string(line), where);
    if (!j.is_object()) fail(path, "line", n, "a line must be a JSON object {\"t\": ..., ...}");
    const json* rotation = nullptr;
    std::string key;
    for (const auto& [k, v] : j.items()) {
      if (k == "t" || k == "position") continue;
      if (k != "quat" && k != "matrix" && k != "rotvec" && k != "euler")
        fail(path, "line", n,
             "unknown key \"" + printable_text(k, kQuotedChars) +
                 "\"; expected \"t\", \"position\" and one of \"quat\", \"matrix\", \"rotvec\", "
                 "\"euler\"");
      if (rotation)
        fail(path, "line", n,
             "the line has both \"" + key + "\" and \"" + k + "\"; give one rotation");
      rotation = &v;
      key = k;
    }
    if (!j.contains("t") || !j["t"].is_number())
      fail(path, "line", n, "the line needs \"t\": its time in seconds, a number");
    if (!rotation)
      fail(path, "line", n,
           "the line has no rotation; give one of \"quat\", \"matrix\", \"rotvec\", \"euler\"");
    double v[9];
    so3::Quaternion q;
    if (key == "quat") {
      numbers(*rotation, 4, key, v, path, n);
      q = quat(v[0], v[1], v[2], v[3], path, n);
    } else if (key == "rotvec") {
      numbers(*rotation, 3, key, v, path, n);
      q = rotvec(v[0], v[1], v[2]);
    } else if (key == "matrix") {
      if (!rotation->is_array() || rotation->size() != 3)
        fail(path, "line", n, "\"matrix\" must be 3 rows of 3 numbers");
      for (int r = 0; r < 3; ++r)
        numbers((*rotation)[r], 3, "matrix[" + std::to_string(r) + "]", v + 3 * r, path, n);
      q = matrix(v, path, n);
    } else {
      if (!rotation->is_object() || !rotation->contains("seq") || !rotation->contains("angles") ||
          rotation->size() != 2 || !(*rotation)["seq"].is_string())
        fail(path, "line", n, "\"euler\" must be {\"seq\": \"ZYX\", \"angles\": [a, b, c]}");
      so3::Sequence seq;
      try {
        seq = so3::parse_sequence((*rotation)["seq"].get<std::string>());
      } catch (const so3::InputError& e) {
        fail(path, "line", n, e.what());
      }
      numbers((*rotation)["angles"], 3, "euler.angles", v, path, n);
      q = euler(v[0], v[1], v[2], seq);
    }
    const double t = j["t"].get<double>();
    if (out.size() == 0) {
      t0 = t;
      out.set_t0(t);
      with_position = j.contains("position");
    } else if (j.contains("position") != with_position) {
      fail(path, "line", n,
           with_position ? "no \"position\", which the first sample has: all or none"
                         : "a \"position\", which the first sample has not: all or none");
    }
    out.reserve_estimate(lines);
    if (with_position) {
      double p[3];
      numbers(j["position"], 3, "position", p, path, n);
      out.add(t - t0, q, {p[0], p[1], p[2]}, n);
    } else {
      out.add(t - t0, q, n);
    }
  }
  return out.finish();
}

}  // namespace rotviz::scene::log
