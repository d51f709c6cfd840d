// The TUM RGB-D benchmark's trajectory format: one pose a line, `timestamp tx ty tz qx qy qz qw`
// (seconds; metres; unit quaternion, scalar LAST, rotating the body frame into the world frame),
// separated by spaces or tabs; `#` starts a comment line; blank lines are skipped.
// Source: https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats
#include "scene/log_reader.hpp"

namespace rotviz::scene::log {

namespace {

// The next field of `line` from `p` (spaces and tabs separate), or an empty view at the end.
std::string_view next_field(const char*& p, const char* end) {
  while (p != end && (*p == ' ' || *p == '\t')) ++p;
  const char* s = p;
  while (p != end && *p != ' ' && *p != '\t') ++p;
  return {s, static_cast<std::size_t>(p - s)};
}

}  // namespace

OrientationLog read_tum(const std::string& path, const LogOptions& opt) {
  static const char* const kNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  LineReader lines(path, opt.open);
  Builder out(path, opt);
  std::vector<std::string_view> all;
  std::string_view line;
  Time first;
  std::string_view f[8];
  double v[8];
  while (lines.next(line)) {
    const char* p = line.data();
    const char* const end = p + line.size();
    f[0] = next_field(p, end);
    if (f[0].empty() || f[0][0] == '#') continue;
    const long n = lines.number();
    const Time t = time(f[0], path, n, "the timestamp");
    int count = 1;
    for (; count < 8; ++count) {
      if (next_number(p, end, v[count])) continue;  // the common case: a plain decimal
      f[count] = next_field(p, end);
      if (f[count].empty()) break;
      v[count] = number(f[count], path, n, kNames[count]);
    }
    if (count < 8 || !next_field(p, end).empty()) {
      split_ws(line, all);
      fail(path, "line", n,
           "expected 8 values (timestamp tx ty tz qx qy qz qw), got " + std::to_string(all.size()));
    }
    if (out.size() == 0) {
      first = t;
      out.set_t0(t.value());
    }
    out.reserve_estimate(lines);
    out.add(t.minus(first), quat(v[7], v[4], v[5], v[6], path, n), {v[1], v[2], v[3]}, n);
  }
  return out.finish();
}

}  // namespace rotviz::scene::log
