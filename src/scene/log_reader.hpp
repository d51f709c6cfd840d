#pragma once
// What the orientation-log readers share (internal to scene/): reading a text file line by line
// with limits, parsing numbers and times exactly, turning a row's values into a unit quaternion
// within the stated tolerances, and collecting the samples (times strictly increasing, repeated
// times warned about, signs made continuous). One reader per format: *_log.cpp.
#include "scene/orientation_log.hpp"
#include "so3/euler.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::scene::log {

/// "FILE, line N: what" (or "row N" for .npy) as one printable line.
[[noreturn]] void fail(const std::string& file, const char* place, long number,
                       const std::string& what);

/// An open file, closed on destruction. Throws SceneError naming the file when it cannot be
/// opened or is a directory. `open` (when not empty) opens it instead of open(2).
class File {
 public:
  explicit File(const std::string& path, const FileOpener& open = {});
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  /// Up to n bytes at the current position; 0 at the end. Throws SceneError on a read error.
  std::size_t read(char* out, std::size_t n);
  /// Up to n bytes at `offset`, not moving the position.
  std::size_t read_at(char* out, std::size_t n, std::uint64_t offset);
  std::uint64_t size() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// A text file's lines, streamed through a buffer of kMaxLogLineBytes plus a chunk. Each line is
/// checked: no NUL byte and valid UTF-8 ("a binary file"), at most kMaxLogLineBytes (refused as
/// soon as the buffer holds that much without a newline). A final '\r' is dropped.
class LineReader {
 public:
  explicit LineReader(const std::string& path, const FileOpener& open = {});
  /// The next line and its 1-based number; false at the end of the file.
  bool next(std::string_view& line);
  long number() const { return number_; }
  const std::string& path() const { return file_.path(); }
  /// Bytes of the lines returned so far, and the file's size (0 for a pipe).
  std::uint64_t consumed() const { return consumed_; }
  std::uint64_t size() const { return size_; }

 private:
  File file_;
  std::uint64_t size_ = 0;
  std::uint64_t consumed_ = 0;
  std::unique_ptr<char[]> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  long number_ = 0;
};

/// Whether a line holds only spaces and tabs.
bool blank(std::string_view line);
/// `s` without leading and trailing spaces and tabs.
std::string_view trim(std::string_view s);
/// Splits at runs of spaces and tabs (TUM, KITTI) into `out` (cleared first).
void split_ws(std::string_view line, std::vector<std::string_view>& out);
/// Splits at each comma, fields trimmed (CSV, EuRoC).
void split_commas(std::string_view line, std::vector<std::string_view>& out);

/// A number of the file: std::from_chars (a leading '+' allowed). Throws (via fail) naming the
/// column `what` when the text is no number or is NaN or infinite.
double number(std::string_view text, const std::string& file, long line, std::string_view what,
              const char* place = "line");

/// The fast path of number() for whitespace-separated fields: skips spaces and tabs from p, reads
/// a plain decimal up to the next space, tab or `end` exactly as number() would, and advances p;
/// false (p unchanged but for the spaces) when the field is anything else (then take the field
/// and number() it, for its value or its message).
bool next_number(const char*& p, const char* end, double& v);

/// A time read exactly enough that differences of nearby times lose nothing to the size of the
/// times themselves (1305031098.6659 s): an integer part and a fraction, t = whole + frac with
/// |frac| < 1 and the sign of whole. A plain decimal also keeps its fraction's digits as an
/// integer (`units` of 10^-digits), so that the difference of two times with the same number of
/// decimals is correctly rounded (0.6758 - 0.6659 gives the double nearest 0.0099).
struct Time {
  std::int64_t whole = 0;
  double frac = 0.0;
  std::int64_t units = 0;
  int digits = -1;  ///< -1: not a plain decimal (units unused)
  /// this - earlier, in the time's unit.
  double minus(const Time& earlier) const;
  double value() const { return static_cast<double>(whole) + frac; }
};
/// A time given as a double, split at its truncation toward zero (|v| >= 9e18: whole = 0).
Time split_time(double v);
/// Parses a decimal time ("-12.5", "1e3", "1305031098.6659"): decimal digits split at the point;
/// anything else std::from_chars reads as a double, split at its floor. Fails as number() does.
Time time(std::string_view text, const std::string& file, long line, std::string_view what,
          const char* place = "line");

/// Unit quaternion of w, x, y, z: refused (via fail) unless | |q| - 1 | <= kLogQuatNormTolerance.
so3::Quaternion quat(double w, double x, double y, double z, const std::string& file, long line,
                     const char* place = "line");
/// Rotation of a row-major 3x3 matrix: refused unless ||M^T M - I||_F <= kLogMatrixTolerance and
/// det > 0; then the nearest rotation.
so3::Quaternion matrix(const double (&m)[9], const std::string& file, long line,
                       const char* place = "line");
/// Rotation of a rotation vector (radians).
so3::Quaternion rotvec(double x, double y, double z);
/// Rotation of three Euler angles (radians) of `seq`.
so3::Quaternion euler(double a, double b, double c, const so3::Sequence& seq);

/// Collects the samples of one file in order, keeping the invariants of OrientationLog.
class Builder {
 public:
  Builder(std::string file, const LogOptions& opt, const char* place = "line");
  /// Adds a sample at `t` seconds from the first sample (the first call: t = 0, t0 its time in
  /// the file). A time before the previous sample's is refused; an equal one is dropped with a
  /// warning (an error when strict). `line` is the sample's line (row).
  void add(double t, const so3::Quaternion& q, long line);
  void add(double t, const so3::Quaternion& q, const so3::Vector3& p, long line);
  void set_t0(double t0) { log_.t0 = t0; }
  std::size_t size() const { return log_.times.size(); }
  /// After kEstimateAfter samples, reserves room for the whole file's, estimated from the bytes
  /// they took (5% more; at most the sample limit): no reallocation copies a large log, and the
  /// memory is that of the samples. Call once a sample; a no-op but at that one sample count.
  void reserve_estimate(const LineReader& lines) {
    if (size() == kEstimateAfter) reserve(lines.consumed(), lines.size());
  }
  /// The log; refused when it holds no sample ("holds no sample: an empty file?").
  OrientationLog finish();

 private:
  static constexpr std::size_t kEstimateAfter = 1024;
  bool accept(double t, long line);
  void reserve(std::uint64_t done, std::uint64_t total);
  OrientationLog log_;
  bool strict_;
  bool positions_;
  std::size_t max_samples_;
  const char* place_;
  std::size_t dropped_warnings_ = 0;
};

/// The sample times of a format without them (KITTI, .npy without a time column): from
/// opt.times_file (one time a line, '#' comments and blank lines skipped, in seconds, taken
/// relative to its first time; read whole, as it is needed before the samples' count is known)
/// or opt.rate (sample i at i / rate). Refused when neither is given.
class GivenTimes {
 public:
  /// `what` names the log in the message: "a KITTI file".
  GivenTimes(const LogOptions& opt, const std::string& file, const char* what);
  /// Sample i's time; refused (naming `line`) when the times file has fewer.
  double at(std::size_t i, long line, const char* place = "line") const;
  /// Refused when the times file has more times than the `count` samples read.
  void check_count(std::size_t count) const;

 private:
  std::string file_;
  std::string times_file_;
  double rate_ = 0.0;
  std::vector<double> times_;
};

// One reader per format.
OrientationLog read_tum(const std::string& path, const LogOptions& opt);
OrientationLog read_euroc(const std::string& path, const LogOptions& opt);
OrientationLog read_kitti(const std::string& path, const LogOptions& opt);
OrientationLog read_csv(const std::string& path, const LogOptions& opt);
OrientationLog read_jsonl(const std::string& path, const LogOptions& opt);
OrientationLog read_npy(const std::string& path, const LogOptions& opt);

}  // namespace rotviz::scene::log
