// The TUM RGB-D benchmark's trajectory format: one pose a line, `timestamp tx ty tz qx qy qz qw`
// (seconds; metres; unit quaternion, scalar LAST, rotating the body frame into the world frame),
// separated by spaces or tabs; `#` starts a comment line; blank lines are skipped.
// Source: https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats
#include "scene/log_reader.hpp"

namespace rotviz::scene::log {

OrientationLog read_tum(const std::string& path, const LogOptions& opt) {
  static const char* const kNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  LineReader lines(path);
  Builder out(path, opt);
  std::vector<std::string_view> f;
  std::string_view line;
  Time first;
  double v[8];
  while (lines.next(line)) {
    split_ws(line, f);
    if (f.empty() || f[0][0] == '#') continue;
    const long n = lines.number();
    if (f.size() != 8)
      fail(path, "line", n,
           "expected 8 values (timestamp tx ty tz qx qy qz qw), got " + std::to_string(f.size()));
    const Time t = time(f[0], path, n, "the timestamp");
    for (int k = 1; k < 8; ++k) v[k] = number(f[k], path, n, kNames[k]);
    if (out.size() == 0) {
      first = t;
      out.set_t0(t.value());
    }
    out.add(t.minus(first), quat(v[7], v[4], v[5], v[6], path, n), {v[1], v[2], v[3]}, n);
  }
  return out.finish();
}

}  // namespace rotviz::scene::log
