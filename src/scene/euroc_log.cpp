// The EuRoC MAV dataset's ground-truth CSV: a header line `#timestamp [ns],p_RS_R_x [m],...,
// q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],...` and further columns (velocities, biases), then one
// state a line. Timestamps are integer nanoseconds (beyond a double's 53 bits: kept as int64, and
// the times relative to the first sample are exact differences); the quaternion is scalar FIRST
// (q_RS_w), rotating the sensor body frame S into the reference frame R. Columns are found by their
// names (the text before " [unit]"), so further or reordered columns do not matter.
// Source: Burri et al., "The EuRoC micro aerial vehicle datasets", IJRR 2016.
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"

#include <charconv>

namespace rotviz::scene::log {

namespace {

// "#timestamp [ns]" -> "timestamp", " q_RS_w []" -> "q_RS_w".
std::string_view column_name(std::string_view field) {
  field = trim(field);
  if (!field.empty() && field[0] == '#') field = trim(field.substr(1));
  const std::size_t bracket = field.find('[');
  if (bracket != std::string_view::npos) field = trim(field.substr(0, bracket));
  return field;
}

}  // namespace

OrientationLog read_euroc(const std::string& path, const LogOptions& opt) {
  static const char* const kNames[8] = {"timestamp", "p_RS_R_x", "p_RS_R_y", "p_RS_R_z",
                                        "q_RS_w",    "q_RS_x",   "q_RS_y",   "q_RS_z"};
  LineReader lines(path, opt.open);
  Builder out(path, opt);
  std::vector<std::string_view> f;
  std::string_view line;
  std::size_t col[8];
  std::size_t columns = 0;
  bool header = false;
  std::int64_t first = 0;
  double v[8];
  while (lines.next(line)) {
    if (blank(line)) continue;
    const long n = lines.number();
    split_commas(line, f);
    if (!header) {
      if (trim(line)[0] != '#')
        fail(path, "line", n,
             "expected the EuRoC header \"#timestamp [ns],p_RS_R_x [m],...,q_RS_w [],...\" first");
      for (int k = 0; k < 8; ++k) {
        col[k] = f.size();
        for (std::size_t i = 0; i < f.size(); ++i)
          if (column_name(f[i]) == kNames[k]) col[k] = i;
        if (col[k] == f.size())
          fail(path, "line", n,
               std::string("the header has no column \"") + kNames[k] +
                   "\" (EuRoC needs #timestamp, p_RS_R_x/y/z and q_RS_w/x/y/z)");
      }
      columns = f.size();
      header = true;
      continue;
    }
    if (trim(line)[0] == '#') continue;
    if (f.size() != columns)
      fail(path, "line", n,
           "expected " + std::to_string(columns) + " columns as in the header, got " +
               std::to_string(f.size()));
    const std::string_view ts = f[col[0]];
    std::int64_t ns = 0;
    const auto res = std::from_chars(ts.data(), ts.data() + ts.size(), ns);
    if (res.ec != std::errc() || res.ptr != ts.data() + ts.size())
      fail(path, "line", n,
           "the timestamp \"" + std::string(ts.substr(0, kQuotedChars)) +
               "\" is not an integer number of nanoseconds");
    for (int k = 1; k < 8; ++k) v[k] = number(f[col[k]], path, n, kNames[k]);
    if (out.size() == 0) {
      first = ns;
      out.set_t0(static_cast<double>(ns) / 1e9);
    }
    // Exact integer difference, then one correctly rounded division.
    const double t = static_cast<double>(ns - first) / 1e9;
    out.reserve_estimate(lines);
    out.add(t, quat(v[4], v[5], v[6], v[7], path, n), {v[1], v[2], v[3]}, n);
  }
  if (!header) throw SceneError(path + " holds no sample: an empty file?");
  return out.finish();
}

}  // namespace rotviz::scene::log
