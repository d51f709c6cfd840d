#include "app/convert/convert_log.hpp"

#include "scene/orientation_log.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rotviz::convert {

namespace {

int usage(const std::string& msg) {
  std::fprintf(stderr, "rotviz convert: error: %s\nRun 'rotviz convert --help' for usage.\n",
               scene::printable_text(msg).c_str());
  return 2;
}

bool parse_number(std::string_view s, double& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && !s.empty() && std::isfinite(v);
}

std::string num(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

// The resampling times: --at A:B:STEP is t_k = A + k STEP for k = 0 .. floor((B - A) / STEP +
// 1e-9) (B itself when within 1e-9 STEP of the last step, so "0:30:0.01" ends at 30 exactly);
// --rate HZ is t_k = k / HZ over [0, duration].
constexpr double kStepSlack = 1e-9;

}  // namespace

int run_log(const LogArgs& args, const Request& req, const Options& opt,
            bool (*write)(const std::string&)) {
  scene::LogOptions lo;
  lo.columns = args.columns;
  lo.times_file = args.times;
  lo.strict = args.strict;
  lo.positions = false;  // not printed
  const bool guess = args.format == "auto";
  if (!guess) {
    const auto f = scene::parse_log_format(args.format);
    if (!f)
      return usage("--format: unknown format \"" + args.format +
                   "\"; valid formats are tum, euroc, kitti, csv, jsonl, npy, auto");
    lo.format = *f;
  }
  double rate = 0.0;
  if (!args.rate.empty() && (!parse_number(args.rate, rate) || rate <= 0.0))
    return usage("--rate must be a number > 0 (samples per second), got \"" + args.rate + "\"");
  lo.rate = rate;
  double a = 0.0, b = 0.0, step = 0.0;
  if (!args.at.empty()) {
    if (!args.rate.empty()) return usage("give --at or --rate, not both");
    const std::size_t c1 = args.at.find(':');
    const std::size_t c2 = c1 == std::string::npos ? c1 : args.at.find(':', c1 + 1);
    const std::string_view at = args.at;
    if (c2 == std::string::npos || !parse_number(at.substr(0, c1), a) ||
        !parse_number(at.substr(c1 + 1, c2 - c1 - 1), b) ||
        !parse_number(at.substr(c2 + 1), step) || step <= 0.0 || b < a)
      return usage(
          "--at must be A:B:STEP (seconds from the first sample, A <= B, STEP > 0), got \"" +
          args.at + "\"");
    if ((b - a) / step + 1 > static_cast<double>(scene::kMaxLogSamples))
      return usage("--at " + args.at + " asks for more than " +
                   std::to_string(scene::kMaxLogSamples) + " times");
  }
  scene::OrientationLog log;
  try {
    if (!guess) scene::check_log_columns(args.columns, lo.format);
  } catch (const scene::SceneError& e) {
    return usage(e.what());
  }
  try {
    if (guess) lo.format = scene::guess_log_format(args.file, lo);
    log = scene::read_orientation_log(args.file, lo);
  } catch (const std::exception& e) {  // SceneError, and never a crash on bad_alloc
    std::fprintf(stderr, "rotviz convert: error: %s\n", scene::printable_text(e.what()).c_str());
    return 1;
  }
  for (const std::string& w : log.warnings)
    std::fprintf(stderr, "rotviz convert: %s\n", scene::printable_text(w).c_str());

  const double duration = log.times.back();
  std::vector<double> times;
  if (!args.at.empty()) {
    const auto n = static_cast<std::size_t>(std::floor((b - a) / step + kStepSlack)) + 1;
    times.reserve(n);
    for (std::size_t k = 0; k < n; ++k) times.push_back(a + static_cast<double>(k) * step);
    if (std::abs(times.back() - b) <= kStepSlack * step) times.back() = b;
    if (a < 0.0 || times.back() > duration)
      std::fprintf(stderr,
                   "rotviz convert: %s: warning: --at %s reaches beyond the log's samples (0 to "
                   "%s s): there the first or last sample is given\n",
                   scene::printable_text(args.file).c_str(), scene::printable_text(args.at).c_str(),
                   num(duration).c_str());
  } else if (!args.rate.empty()) {
    if (duration * rate + 1 > static_cast<double>(scene::kMaxLogSamples))
      return usage("--rate " + args.rate + " asks for more than " +
                   std::to_string(scene::kMaxLogSamples) + " times over the log's " +
                   num(duration) + " s");
    const auto n = static_cast<std::size_t>(std::floor(duration * rate + kStepSlack)) + 1;
    times.reserve(n);
    for (std::size_t k = 0; k < n; ++k) times.push_back(static_cast<double>(k) / rate);
  }

  constexpr std::size_t kFlushAt = 1 << 20;
  std::string out;
  out.reserve(2 * kFlushAt);
  auto emit = [&](double t, const so3::Quaternion& q) {
    const so3::Quaternion c = so3::canonical(q);
    out += "{\"t\":";
    append_number(out, t);
    out += ',';
    append_json_members(out, Rotation{c, so3::to_matrix(c)}, req, opt);
    out += "}\n";
    if (out.size() >= kFlushAt) {
      if (!write(out)) return false;
      out.clear();
    }
    return true;
  };
  if (times.empty() && args.at.empty() && args.rate.empty()) {
    for (std::size_t i = 0; i < log.times.size(); ++i)
      if (!emit(log.times[i], log.rotations[i])) return 1;
  } else {
    for (const double t : times)
      if (!emit(t, scene::sample_at(log, t))) return 1;
  }
  return write(out) ? 0 : 1;
}

}  // namespace rotviz::convert
