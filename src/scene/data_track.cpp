#include "scene/data_track.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotviz::scene {
namespace {

using nlohmann::json;

std::string seconds(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

// A number written as a JSON number (a data block is read before any parameter exists).
double number_field(const json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  const json& v = j[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw SceneError(where + "." + key + ": expected a finite number");
  return v.get<double>();
}

bool flag_field(const json& j, const char* key, bool fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_boolean()) throw SceneError(where + "." + key + ": expected true or false");
  return j[key].get<bool>();
}

std::string text_field(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return {};
  if (!j[key].is_string() || j[key].get<std::string>().empty())
    throw SceneError(where + "." + key + ": expected a non-empty string");
  return j[key].get<std::string>();
}

}  // namespace

so3::Quaternion DataTrack::at(double s) const {
  if (!(s > times.front())) return rotations.front();
  if (s >= times.back()) return rotations.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), s) - times.begin()) -
      1;  // times[i] <= s < times[i + 1]
  const double u = (s - times[i]) / (times[i + 1] - times[i]);
  return so3::slerp(rotations[i], rotations[i + 1], u, true);
}

std::pair<std::size_t, std::size_t> DataTrack::inside(double s0, double s1) const {
  const std::size_t first =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), s0) - times.begin());
  const std::size_t last =
      static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), s1) - times.begin());
  return {first, std::max(first, last)};
}

const FieldTable& data_track_fields() {
  static const FieldTable t = [] {
    FieldTable d{
        "data_track",
        "a recorded log whose samples are the track's keys (docs/recorded-orientations.md)",
        {Field("file", FieldKind::text,
               "the log, relative to the scene file's folder (and inside it)")
             .sized(1),
         Field("array", FieldKind::text,
               "instead of file: a log held in memory by that name (Python: tracks=)")
             .sized(1),
         Field("samples", FieldKind::any,
               "instead of a log: the track's samples [[s, w, x, y, z], ...] as they are (seconds "
               "on the track, a unit quaternion), a rendered figure's record of its log"),
         Field("format", FieldKind::word, "the log's format; auto: by extension and first line")
             .one_of({"auto", "tum", "euroc", "kitti", "csv", "jsonl", "npy"})
             .defaults("auto"),
         Field("columns", FieldKind::any,
               "csv and npy: the columns, as rotviz convert's --columns (an object)"),
         Field("times", FieldKind::text, "kitti and npy without time: a file of one time a line")
             .sized(1),
         Field("rate", FieldKind::scalar, "formats without times: samples per second")
             .between(0, 1e9, true),
         Field("strict", FieldKind::flag, "a repeated time is an error, not a warning")
             .defaults("false"),
         Field("window", FieldKind::scalars,
               "[from, to]: the seconds (from the log's first sample) the track keeps")
             .sized(2),
         Field("zero", FieldKind::flag,
               "the window's start is the track's time 0 (false: the file's own times)")
             .defaults("true"),
         Field("scale", FieldKind::scalar, "track seconds per log second")
             .defaults("1")
             .between(0, 1e9, true),
         Field("offset", FieldKind::scalar, "seconds added to the track's times").defaults("0")}};
    d.exclusive = {"file", "array", "samples"};
    d.exclusive_required = true;
    return d;
  }();
  return t;
}

namespace {

// The log a data block reads from a file: the one it names (its reading options applied) or
// --data's (format auto, the block's columns and times not applied).
OrientationLog read_file_log(const json& j, const std::string& where, const DataFiles& files) {
  LogOptions opt;
  opt.positions = false;
  opt.strict = flag_field(j, "strict", false, where);
  opt.rate = number_field(j, "rate", 0.0, where);
  if (j.contains("rate") && !(opt.rate > 0))
    throw SceneError(where + ".rate: expected a positive number");
  std::string format = j.contains("format") ? text_field(j, "format", where) : "auto";
  std::string path = text_field(j, "file", where);
  if (files.given.empty()) {
    if (!files.open) throw SceneError(where + ".file: " + files.refusal);
    opt.open = files.open;
    opt.times_file = text_field(j, "times", where);
    if (j.contains("columns")) {
      if (!j["columns"].is_object()) throw SceneError(where + ".columns: expected an object");
      opt.columns = j["columns"].dump();
    }
  } else {
    path = files.given;
    format = "auto";
  }
  if (format != "auto") {
    const std::optional<LogFormat> f = parse_log_format(format);
    if (!f) {
      throw SceneError(where + ".format: unknown format '" + format +
                       "' (allowed: auto, tum, euroc, kitti, csv, jsonl, npy)");
    }
    opt.format = *f;
  }
  try {
    if (format != "auto") check_log_columns(opt.columns, opt.format);
  } catch (const SceneError& e) {
    throw SceneError(where + ".columns: " + e.what());
  }
  try {
    if (format == "auto") opt.format = guess_log_format(path, opt);
    return read_orientation_log(path, opt);
  } catch (const SceneError& e) {
    throw SceneError(where + ": " + e.what());
  }
}

// The log a data block names with "array": one of files.arrays.
std::shared_ptr<const OrientationLog> array_named(const json& j, const std::string& where,
                                                  const DataFiles& files) {
  for (const char* key : {"file", "format", "columns", "times", "rate", "strict"}) {
    if (j.contains(key))
      throw SceneError(where + "." + key + ": a data block names a file or an array, and an " +
                       "array is read as it is (no " + key + ")");
  }
  const std::string name = text_field(j, "array", where);
  const auto found = files.arrays.find(name);
  if (found != files.arrays.end()) return found->second;
  std::vector<std::string> names;
  for (const auto& [n, log] : files.arrays) names.push_back(n);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw SceneError(where + ".array: no array '" + name + "'" + did_you_mean(name, names) +
                   (names.empty() ? "; arrays are given by the Python module's tracks= "
                                    "(rotviz.Figure(scene, tracks={\"" +
                                        name + "\": rotviz.track(times, rotations)}))"
                                  : "; the arrays given: " + known));
}

// {"samples": [[s, w, x, y, z], ...]}: times strictly increasing, quaternions of unit norm within
// the log tolerance (normalized unless already within 4 ulps of 1, so a record's samples are kept
// bit for bit) and sign-continuous, at most kMaxLogSamples.
std::shared_ptr<const DataTrack> read_samples(const json& rows, const std::string& here) {
  if (!rows.is_array() || rows.empty())
    throw SceneError(here + ": expected a non-empty list of [s, w, x, y, z]");
  if (rows.size() > kMaxLogSamples)
    throw SceneError(here + ": more than " + std::to_string(kMaxLogSamples) + " samples");
  auto track = std::make_shared<DataTrack>();
  track->file = "samples";
  track->times.reserve(rows.size());
  track->rotations.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = here + "[" + std::to_string(i) + "]";
    const json& r = rows[i];
    double v[5];
    bool ok = r.is_array() && r.size() == 5;
    for (std::size_t k = 0; ok && k < 5; ++k) {
      ok = r[k].is_number() && std::isfinite(r[k].get<double>());
      if (ok) v[k] = r[k].get<double>();
    }
    if (!ok) throw SceneError(at + ": expected [s, w, x, y, z], five finite numbers");
    if (i > 0 && !(v[0] > track->times.back()))
      throw SceneError(at + ": the time " + seconds(v[0]) + " s does not follow " +
                       seconds(track->times.back()) + " s (times must increase)");
    const double n = std::sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3] + v[4] * v[4]);
    if (!(std::abs(n - 1.0) <= kLogQuatNormTolerance))
      throw SceneError(at + ": the quaternion has norm " + seconds(n) +
                       "; a rotation needs | |q| - 1 | <= " + seconds(kLogQuatNormTolerance));
    const double d = std::abs(n - 1.0) <= 4 * std::numeric_limits<double>::epsilon() ? 1.0 : n;
    so3::Quaternion q{v[1] / d, v[2] / d, v[3] / d, v[4] / d};
    if (!track->rotations.empty()) {
      const so3::Quaternion& p = track->rotations.back();
      if (p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0.0) q = {-q.w, -q.x, -q.y, -q.z};
    }
    track->times.push_back(v[0]);
    track->rotations.push_back(q);
  }
  return track;
}

}  // namespace

json samples_block(const DataTrack& track) {
  json rows = json::array();
  for (std::size_t i = 0; i < track.times.size(); ++i) {
    const so3::Quaternion& q = track.rotations[i];
    rows.push_back({track.times[i], q.w, q.x, q.y, q.z});
  }
  return json{{"samples", std::move(rows)}};
}

std::shared_ptr<const DataTrack> read_data_track(const json& j, const std::string& where,
                                                 const DataFiles& files) {
  const FieldTable& fields = data_track_fields();
  fields.check(j, where);
  const bool inline_samples = j.contains("samples");
  if (inline_samples) {
    for (const auto& [key, value] : j.items()) {
      if (key != "samples")
        throw SceneError(where + "." + key + ": a data block with \"samples\" holds the track " +
                         "as it is, and takes nothing else");
    }
  }
  OrientationLog read;
  std::shared_ptr<const OrientationLog> held;
  if (files.given_log) {
    held = files.given_log;
  } else if (!files.given.empty()) {
    read = read_file_log(j, where, files);
  } else if (inline_samples) {
    return read_samples(j["samples"], where + ".samples");
  } else if (j.contains("array")) {
    held = array_named(j, where, files);
  } else {
    read = read_file_log(j, where, files);
  }
  const OrientationLog& log = held ? *held : read;
  const std::string path = log.file;

  const double last = log.times.back();
  double from = 0.0, to = last;
  if (j.contains("window")) {
    const json& w = j["window"];
    if (!w.is_array() || w.size() != 2 || !w[0].is_number() || !w[1].is_number() ||
        !std::isfinite(w[0].get<double>()) || !std::isfinite(w[1].get<double>()) ||
        !(w[0].get<double>() < w[1].get<double>())) {
      throw SceneError(where + ".window: expected [from, to], two numbers of seconds, from < to");
    }
    from = w[0].get<double>();
    to = w[1].get<double>();
    if (to < 0.0 || from > last) {
      throw SceneError(where + ".window: [" + seconds(from) + ", " + seconds(to) +
                       "] s holds nothing of the log, which spans 0 to " + seconds(last) +
                       " s from its first sample");
    }
    from = std::max(from, 0.0);
    to = std::min(to, last);
  }
  const bool zero = flag_field(j, "zero", true, where);
  const double scale = number_field(j, "scale", 1.0, where);
  if (!(scale > 0)) throw SceneError(where + ".scale: expected a positive number");
  const double offset = number_field(j, "offset", 0.0, where);
  // s = scale · (τ − origin) + offset: the window's start at 0, or the file's own times.
  const double origin = zero ? from : -log.t0;

  auto track = std::make_shared<DataTrack>();
  track->file = path;
  track->warnings = log.warnings;
  auto keep = [&](double tau, const so3::Quaternion& q) {
    const double s = scale * (tau - origin) + offset;
    if (!track->times.empty() && !(s > track->times.back())) return;  // lost to rounding
    track->times.push_back(s);
    track->rotations.push_back(q);
  };
  const auto begin = std::lower_bound(log.times.begin(), log.times.end(), from);
  const auto end = std::upper_bound(log.times.begin(), log.times.end(), to);
  const std::size_t first = static_cast<std::size_t>(begin - log.times.begin());
  const std::size_t past = static_cast<std::size_t>(end - log.times.begin());
  track->times.reserve(past - first + 2);
  track->rotations.reserve(past - first + 2);
  // A window between samples starts and ends with the slerp there (neighbours of a
  // sign-continuous log, so the kept samples stay sign-continuous).
  if (first == past || log.times[first] > from) keep(from, sample_at(log, from));
  for (std::size_t i = first; i < past; ++i) keep(log.times[i], log.rotations[i]);
  if (to > from && (first == past || log.times[past - 1] < to)) keep(to, sample_at(log, to));
  return track;
}

}  // namespace rotviz::scene
