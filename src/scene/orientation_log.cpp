#include "scene/orientation_log.hpp"

#include "scene/log_columns.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"

#include <algorithm>

namespace rotviz::scene {

namespace {

std::string extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot + 1);
  for (char& c : e)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return e;
}

// The first line that is neither blank nor a '#' comment (EuRoC's header starts with '#': the
// first line is returned as well when it is "#timestamp..."), or "" for none in the first lines.
std::string first_line(const std::string& path, const FileOpener& open) {
  log::LineReader lines(path, open);
  std::string_view line;
  while (lines.next(line)) {
    const std::string_view t = log::trim(line);
    if (t.substr(0, 10) == "#timestamp") return std::string(t);
    if (t.empty() || t[0] == '#') continue;
    return std::string(t);
  }
  return {};
}

}  // namespace

OrientationLog read_orientation_log(const std::string& path, const LogOptions& opt) {
  switch (opt.format) {
    case LogFormat::Tum:
      return log::read_tum(path, opt);
    case LogFormat::Euroc:
      return log::read_euroc(path, opt);
    case LogFormat::Kitti:
      return log::read_kitti(path, opt);
    case LogFormat::Csv:
      return log::read_csv(path, opt);
    case LogFormat::Jsonl:
      return log::read_jsonl(path, opt);
    case LogFormat::Npy:
      return log::read_npy(path, opt);
  }
  throw SceneError("unknown log format");
}

std::optional<LogFormat> parse_log_format(const std::string& name) {
  if (name == "tum") return LogFormat::Tum;
  if (name == "euroc") return LogFormat::Euroc;
  if (name == "kitti") return LogFormat::Kitti;
  if (name == "csv") return LogFormat::Csv;
  if (name == "jsonl") return LogFormat::Jsonl;
  if (name == "npy") return LogFormat::Npy;
  return std::nullopt;
}

void check_log_columns(const std::string& columns, LogFormat format) {
  if (!columns.empty()) log::parse_column_spec(columns, format == LogFormat::Npy);
}

LogFormat guess_log_format(const std::string& path, const LogOptions& opt) {
  const std::string ext = extension(path);
  if (ext == "npy") return LogFormat::Npy;  // N x 4 without columns is refused by the reader
  if (ext == "jsonl" || ext == "ndjson") return LogFormat::Jsonl;
  const std::string first = first_line(path, opt.open);
  if (first.empty()) throw SceneError(path + " holds no sample: an empty file?");
  if (first.rfind("#timestamp", 0) == 0 && first.find("q_RS_w") != std::string::npos)
    return LogFormat::Euroc;
  if (first[0] == '{') return LogFormat::Jsonl;
  if (ext == "csv" || first.find(',') != std::string::npos) {
    if (!opt.columns.empty()) return LogFormat::Csv;
    throw SceneError(path +
                     ": a CSV file's quaternion order is not guessed; give --format csv "
                     "--columns '{\"time\": \"t\", \"quat\": [\"qw\", \"qx\", \"qy\", \"qz\"]}' "
                     "naming its columns");
  }
  std::vector<std::string_view> fields;
  log::split_ws(first, fields);
  if (fields.size() == 8) return LogFormat::Tum;
  if (fields.size() == 12) return LogFormat::Kitti;
  throw SceneError(path + ": cannot tell its format from its first line (" +
                   std::to_string(fields.size()) + " values; TUM has 8, KITTI 12); give --format");
}

so3::Quaternion sample_at(const OrientationLog& log, double t) {
  const std::vector<double>& ts = log.times;
  if (!(t > 0.0)) return log.rotations.front();
  if (t >= ts.back()) return log.rotations.back();
  // ts[i] <= t < ts[i + 1]
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const double u = (t - ts[i]) / (ts[i + 1] - ts[i]);
  return so3::slerp(log.rotations[i], log.rotations[i + 1], u, true);
}

}  // namespace rotviz::scene
