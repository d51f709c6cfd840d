// `rotviz convert`: JSON Lines on stdin -> JSON Lines on stdout, or one rotation from the command
// line. The contract (issue 3 item 6) is documented in docs/convert.md.
#include "app/convert/convert.hpp"

#include "app/convert/convert_json.hpp"
#include "app/convert/convert_line.hpp"
#include "app/convert/convert_log.hpp"
#include "app/convert/convert_rotation.hpp"
#include "scene/user_text.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace rotviz {

namespace {

using convert::Options;
using convert::Request;

struct ConvertArgs {
  std::string to;
  std::string from;
  bool degrees = false;
  bool json = false;
  std::string tolerance;
  std::vector<std::string> values;
  convert::LogArgs log;  // --from-file and its options
};

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "rotviz convert: error: %s\nRun 'rotviz convert --help' for usage.\n",
               scene::printable_text(msg).c_str());
  return 2;
}

bool write_all(const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, s.data() + done, s.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

int run_stream(const Request& req, const Options& opt) {
  constexpr size_t kChunk = 1 << 20;    // read up to 1 MiB at a time
  constexpr size_t kFlushAt = 1 << 20;  // write when 1 MiB of output is buffered
  std::unique_ptr<char[]> buf(new char[kChunk]);
  std::string pending;    // an incomplete last line
  bool overlong = false;  // the current line is beyond kMaxLineBytes: skipped up to its end
  std::string out;
  out.reserve(2 * kFlushAt);
  long number = 0;
  bool failed = false;
  const std::string too_long =
      "the line is longer than " + std::to_string(convert::kMaxLineBytes) + " bytes";
  for (;;) {
    const ssize_t n = ::read(STDIN_FILENO, buf.get(), kChunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "rotviz convert: error: cannot read stdin\n");
      return 1;
    }
    if (n == 0) break;
    std::string_view chunk(buf.get(), static_cast<size_t>(n));
    size_t start = 0;
    for (;;) {
      const size_t nl = chunk.find('\n', start);
      if (nl == std::string_view::npos) break;
      std::string_view line = chunk.substr(start, nl - start);
      if (overlong || pending.size() + line.size() > convert::kMaxLineBytes) {
        convert::append_line_error(out, too_long, ++number);
        failed = true;
      } else {
        if (!pending.empty()) {
          pending.append(line);
          line = pending;
        }
        failed |= !convert::convert_line(line, ++number, req, opt, out);
      }
      pending.clear();
      overlong = false;
      start = nl + 1;
      if (out.size() >= kFlushAt) {
        if (!write_all(out)) return 1;
        out.clear();
      }
    }
    if (overlong || pending.size() + (chunk.size() - start) > convert::kMaxLineBytes) {
      overlong = true;
      pending.clear();
    } else {
      pending.append(chunk.substr(start));
    }
    // Flush what is done before blocking on the next read (interactive use sees each line).
    if (!out.empty()) {
      if (!write_all(out)) return 1;
      out.clear();
    }
  }
  if (overlong) {
    convert::append_line_error(out, too_long, ++number);
    failed = true;
  } else if (!pending.empty()) {
    failed |= !convert::convert_line(pending, ++number, req, opt, out);
  }
  if (!write_all(out)) return 1;
  return failed ? 1 : 0;
}

int run_single(const ConvertArgs& args, const Request& req, const Options& opt) {
  std::vector<double> values;
  for (const std::string& s : args.values) {
    double v = 0.0;
    const char* first = s.data();
    if (!s.empty() && s[0] == '+') ++first;
    const auto res = std::from_chars(first, s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size())
      return usage_error("value \"" + s + "\" is not a number");
    values.push_back(v);
  }
  try {
    const convert::Rotation rot = convert::rotation_from_values(args.from, values, opt);
    if (args.json) {
      std::string out = "{";
      convert::append_json_members(out, rot, req, opt);
      out += "}\n";
      write_all(out);
    } else {
      write_all(convert::format_for_person(rot, req, opt));
    }
    return 0;
  } catch (const convert::UsageError& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    if (args.json) {
      std::string out = "{\"error\":";
      convert::append_string(out, e.what());
      out += "}\n";
      write_all(out);
    }
    std::fprintf(stderr, "rotviz convert: error: %s\n", scene::printable_text(e.what()).c_str());
    return 1;
  }
}

int run_convert(CLI::App& app, const ConvertArgs& args) {
  if (!app.remaining().empty()) {
    std::string extra;
    for (const std::string& s : app.remaining()) extra += " " + s;
    return usage_error("unexpected argument(s):" + extra);
  }
  if (args.to.empty()) return usage_error("--to KINDS is required, e.g. --to quat,euler:ZYZ");
  Request req;
  Options opt;
  opt.degrees = args.degrees;
  try {
    req = convert::parse_kinds(args.to);
  } catch (const convert::UsageError& e) {
    return usage_error(e.what());
  }
  if (!args.tolerance.empty()) {
    double t = 0.0;
    const auto res =
        std::from_chars(args.tolerance.data(), args.tolerance.data() + args.tolerance.size(), t);
    if (res.ec != std::errc() || res.ptr != args.tolerance.data() + args.tolerance.size() ||
        !std::isfinite(t) || t < 0.0)
      return usage_error("--singularity-tolerance must be a number >= 0, got \"" + args.tolerance +
                         "\"");
    opt.tolerance = convert::to_radians(t, opt);
  }
  if (!args.log.file.empty()) {
    if (!args.from.empty() || !args.values.empty())
      return usage_error("--from-file reads rotations from a file: no --from or values with it");
    return convert::run_log(args.log, req, opt, write_all);
  }
  const convert::LogArgs no_log;
  if (args.log.format != no_log.format || !args.log.columns.empty() || !args.log.times.empty() ||
      args.log.strict || !args.log.at.empty() || !args.log.rate.empty())
    return usage_error(
        "--format, --columns, --times, --strict, --at and --rate go with --from-file FILE");
  if (args.from.empty()) {
    if (!args.values.empty())
      return usage_error(
          "values on the command line need --from KIND (without it, JSON Lines "
          "are read from stdin)");
    return run_stream(req, opt);
  }
  return run_single(args, req, opt);
}

}  // namespace

Command add_convert_command(CLI::App& root) {
  auto args = std::make_shared<ConvertArgs>();
  Command cmd;
  CLI::App* app = root.add_subcommand(
      "convert",
      "Convert rotations between matrix, quaternion, rotation vector, axis-angle and Euler "
      "angles.\n"
      "  rotviz convert --to KINDS [--degrees] < in.jsonl    JSON Lines in, one JSON line out "
      "per line\n"
      "  rotviz convert --from KIND --to KINDS [--json] V... one rotation from the command line\n"
      "  rotviz convert --from-file LOG --format F --to KINDS [--at A:B:STEP | --rate HZ]\n"
      "                                                    a recorded log, one line per sample\n"
      "Input lines: {\"matrix\": [[..],[..],[..]]} | {\"quat\": [w,x,y,z]} | {\"rotvec\": "
      "[x,y,z]} |\n"
      "  {\"axis_angle\": {\"axis\": [x,y,z], \"angle\": a}} | {\"euler\": {\"seq\": \"ZYZ\", "
      "\"angles\": [a,b,c]}},\n"
      "  optional \"id\" (echoed) and \"project\": true (matrix: use the nearest rotation).\n"
      "Exit status: 0 all converted, 1 some line failed, 2 usage error.");
  cmd.app = app;
  app->add_option("--to", args->to,
                  "Comma-separated output kinds: matrix, quat, rotvec, axis-angle, euler:SEQ "
                  "(SEQ one of the 24: XYZ..ZYZ intrinsic, xyz..zyz extrinsic)");
  app->add_option("--from", args->from,
                  "Input kind of the values V...: matrix (9, row-major), quat (w x y z), rotvec "
                  "(3), axis-angle (x y z angle), euler:SEQ (3)");
  app->add_flag("--degrees", args->degrees, "Angles in and out in degrees instead of radians");
  app->add_flag("--json", args->json, "With --from: print one JSON line instead of text");
  app->add_option("--singularity-tolerance", args->tolerance,
                  "An Euler solution is singular (gimbal lock) when the rotation is within this "
                  "angle of a singular one; in radians, or degrees with --degrees "
                  "(default 1e-8 rad)");
  app->add_option("--from-file", args->log.file,
                  "Read a recorded orientation log (docs/recorded-orientations.md) and write one "
                  "line {\"t\": seconds from its first sample, ...} per sample or resampled time");
  app->add_option("--format", args->log.format,
                  "The log's format: tum, euroc, kitti, csv, jsonl, npy or auto (by extension and "
                  "first line; never guesses a quaternion order)");
  app->add_option("--columns", args->log.columns,
                  "csv and npy: which columns hold what, as JSON, e.g. {\"time\": \"t\", "
                  "\"quat\": [\"qw\", \"qx\", \"qy\", \"qz\"]} (w, x, y, z in that order)");
  app->add_option("--times", args->log.times,
                  "kitti (and logs without a time column): a file of one time a line, seconds");
  app->add_flag("--strict", args->log.strict,
                "A repeated time in the log is an error, not a warning");
  app->add_option("--at", args->log.at,
                  "Resample at A, A+STEP, ... up to B (seconds from the first sample; B included "
                  "when it falls on a step): slerp between the neighbouring samples");
  app->add_option("--rate", args->log.rate,
                  "Resample at HZ times per second over the whole log (kitti without --times: "
                  "also the samples' rate)");
  app->add_option("values", args->values, "The rotation's values, with --from")->allow_extra_args();
  app->allow_extras();
  app->positionals_at_end(false);
  cmd.run = [app, args] { return run_convert(*app, *args); };
  return cmd;
}

}  // namespace rotviz
