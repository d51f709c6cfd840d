// The KITTI odometry benchmark's pose format: one pose a line, 12 numbers separated by spaces,
// the row-major 3x4 matrix [R | t] (r11 r12 r13 t1 r21 r22 r23 t2 r31 r32 r33 t3) that maps the
// camera frame of that pose into the first camera's frame. No times: a times file (KITTI's
// times.txt, one time in seconds a line) or a rate gives them.
// Source: Geiger et al., "Are we ready for autonomous driving?", CVPR 2012 (devkit readme).
#include "scene/log_reader.hpp"

namespace rotviz::scene::log {

OrientationLog read_kitti(const std::string& path, const LogOptions& opt) {
  const GivenTimes times(opt, path, "a KITTI file");
  LineReader lines(path, opt.open);
  Builder out(path, opt);
  std::vector<std::string_view> f;
  std::string_view line;
  std::size_t count = 0;
  double v[12];
  while (lines.next(line)) {
    split_ws(line, f);
    if (f.empty() || f[0][0] == '#') continue;
    const long n = lines.number();
    if (f.size() != 12)
      fail(path, "line", n,
           "expected 12 values (the 3x4 matrix [R | t], row-major), got " +
               std::to_string(f.size()));
    for (int k = 0; k < 12; ++k) v[k] = number(f[k], path, n, "value " + std::to_string(k + 1));
    const double m[9] = {v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]};
    const double t = times.at(count++, n);
    out.reserve_estimate(lines);
    out.add(t, matrix(m, path, n), {v[3], v[7], v[11]}, n);
  }
  times.check_count(count);
  return out.finish();
}

}  // namespace rotviz::scene::log
