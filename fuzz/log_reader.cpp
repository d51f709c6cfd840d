// Fuzz target: the orientation-log readers (issue 25; docs/recorded-orientations.md), one target
// dispatching on the first byte: byte 0 picks the format (tum, euroc, kitti, csv, jsonl, npy,
// and auto: by first line), byte 1 its options (KITTI and .npy times from a rate; csv and npy
// columns; strict), and the rest is the file, read from an anonymous memory file through
// LogOptions::open as a scene's data track reads its log. A SceneError is the expected answer to
// a bad file, with a printable message (valid UTF-8, no control character); a log read must keep
// its invariants (times from 0, strictly increasing; unit, sign-continuous rotations), checked
// here with sample_at between its samples; anything else is a bug.
#include "scene/orientation_log.hpp"
#include "scene/scene_error.hpp"
#include "strict_json.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotviz::scene;
  if (size < 2) return 0;
  const int fd = memfd_create("log", MFD_CLOEXEC);
  if (fd < 0) std::abort();
  for (std::size_t done = 2; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  static const char* const kNames[] = {"tum", "euroc", "kitti", "csv", "jsonl", "npy", "auto"};
  const std::string format = kNames[data[0] % 7];
  const unsigned options = data[1];
  LogOptions opt;
  opt.rate = 10;
  opt.strict = (options & 1) != 0;
  opt.max_samples = 100000;  // a fuzzer's input is far smaller; the limit itself is tested
  opt.open = [fd](const std::string&) {
    ::lseek(fd, 0, SEEK_SET);
    return ::dup(fd);
  };
  if (format == "csv")
    opt.columns =
        (options & 2)
            ? R"({"time": "t", "euler": {"columns": ["a", "b", "c"], "sequence": "ZYX", "unit": "deg"}})"
            : R"({"time": "t", "quat": ["qw", "qx", "qy", "qz"]})";
  if (format == "npy" && (options & 2)) opt.columns = R"({"time": 0, "quat": [1, 2, 3, 4]})";
  const std::string path = (options & 4) ? "log.npy" : "log.txt";
  try {
    opt.format = format == "auto" ? guess_log_format(path, opt) : *parse_log_format(format);
    const OrientationLog log = read_orientation_log(path, opt);
    if (log.times.empty() || log.times[0] != 0.0 || log.rotations.size() != log.times.size())
      std::abort();
    for (std::size_t i = 0; i < log.times.size(); ++i) {
      const rotviz::so3::Quaternion& q = log.rotations[i];
      if (std::abs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1) > 1e-12) std::abort();
      if (i == 0) continue;
      const rotviz::so3::Quaternion& p = log.rotations[i - 1];
      if (!(log.times[i] > log.times[i - 1])) std::abort();
      if (p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0) std::abort();
      const rotviz::so3::Quaternion m = sample_at(log, 0.5 * (log.times[i - 1] + log.times[i]));
      if (!std::isfinite(m.w + m.x + m.y + m.z)) std::abort();
    }
    for (const std::string& w : log.warnings)
      if (!rotviz::fuzz::printable_message(w)) std::abort();
  } catch (const SceneError& e) {
    if (!rotviz::fuzz::printable_message(e.what())) std::abort();
  }
  ::close(fd);
  return 0;
}
