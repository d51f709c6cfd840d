// CSV with a header line and columns named by the user (log_columns.hpp): comma-separated, the
// first non-blank line the header (a leading '#' and double quotes around names dropped), one
// sample a line after it; lines starting with '#' after the header are comments. Times in
// seconds, read exactly enough for large epoch times; without a "time" column, --times or
// --rate gives them.
#include "scene/log_columns.hpp"
#include "scene/log_reader.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"

#include <memory>

namespace rotviz::scene::log {

namespace {

std::string_view header_name(std::string_view field) {
  field = trim(field);
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = field.substr(1, field.size() - 2);
  return field;
}

std::size_t find_column(const std::vector<std::string>& header, const std::string& name,
                        const std::string& path, long line) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string names;
  for (std::size_t i = 0; i < header.size() && i < 20; ++i)
    names += (i ? ", " : "") + printable_text(header[i], kQuotedChars);
  if (header.size() > 20) names += ", ...";
  fail(path, "line", line,
       "the header has no column \"" + printable_text(name, kQuotedChars) +
           "\" named in --columns (its columns: " + names + ")");
}

}  // namespace

OrientationLog read_csv(const std::string& path, const LogOptions& opt) {
  if (opt.columns.empty())
    throw SceneError(path +
                     ": a CSV log needs --columns naming its columns, e.g. {\"time\": \"t\", "
                     "\"quat\": [\"qw\", \"qx\", \"qy\", \"qz\"]} (the quaternion order is never "
                     "guessed)");
  const ColumnSpec spec = parse_column_spec(opt.columns, false);
  std::unique_ptr<GivenTimes> given;
  if (!spec.has_time)
    given = std::make_unique<GivenTimes>(opt, path, "a CSV log without a \"time\" column");
  LineReader lines(path, opt.open);
  Builder out(path, opt);
  std::vector<std::string_view> f;
  std::vector<std::string> header;
  std::string_view line;
  std::size_t time_col = 0;
  std::vector<std::size_t> rot_cols, pos_cols;
  double v[9];
  Time first;
  std::size_t count = 0;
  while (lines.next(line)) {
    if (blank(line)) continue;
    const long n = lines.number();
    if (header.empty()) {
      std::string_view h = trim(line);
      if (h[0] == '#') h = h.substr(1);
      split_commas(h, f);
      for (const std::string_view name : f) header.emplace_back(header_name(name));
      if (spec.has_time) time_col = find_column(header, spec.time.name, path, n);
      for (const auto& c : spec.rotation) rot_cols.push_back(find_column(header, c.name, path, n));
      for (const auto& c : spec.position) pos_cols.push_back(find_column(header, c.name, path, n));
      continue;
    }
    if (trim(line)[0] == '#') continue;
    split_commas(line, f);
    if (f.size() != header.size())
      fail(path, "line", n,
           "expected " + std::to_string(header.size()) + " columns as in the header, got " +
               std::to_string(f.size()));
    for (std::size_t k = 0; k < rot_cols.size(); ++k)
      v[k] = number(f[rot_cols[k]], path, n, "column \"" + header[rot_cols[k]] + "\"");
    double t = 0.0;
    if (spec.has_time) {
      const Time tt = time(f[time_col], path, n, "column \"" + header[time_col] + "\"");
      if (out.size() == 0) {
        first = tt;
        out.set_t0(tt.value());
      }
      t = tt.minus(first);
    } else {
      t = given->at(count, n);
    }
    ++count;
    const so3::Quaternion q = rotation_of(spec, v, path, n, "line");
    out.reserve_estimate(lines);
    if (pos_cols.empty()) {
      out.add(t, q, n);
    } else {
      double p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = number(f[pos_cols[k]], path, n, "column \"" + header[pos_cols[k]] + "\"");
      out.add(t, q, {p[0], p[1], p[2]}, n);
    }
  }
  if (given) given->check_count(count);
  return out.finish();
}

}  // namespace rotviz::scene::log
