#pragma once
// Recorded orientations (issue 25): a log of timed rotations read from a trajectory file (TUM,
// EuRoC ground truth, KITTI poses, CSV with named columns, JSON Lines, NumPy .npy), and the
// rotation at any time between its samples. The formats, tolerances and limits are documented in
// docs/recorded-orientations.md. No GL.
#include "so3/quaternion.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rotviz::scene {

enum class LogFormat { Tum, Euroc, Kitti, Csv, Jsonl, Npy };

/// The samples a log may hold: a longer file is refused (at its first sample beyond).
constexpr std::size_t kMaxLogSamples = 10'000'000;
/// The longest line of a text log: a longer one is refused without being held in memory.
constexpr std::size_t kMaxLogLineBytes = 1u << 20;
/// The longest header of a .npy file (NumPy's own reading limit).
constexpr std::size_t kMaxNpyHeaderBytes = 10000;
/// The warnings a log keeps word for word; beyond them one line counts the rest.
constexpr std::size_t kMaxLogWarnings = 20;
/// A quaternion is accepted when | |q| - 1 | <= kLogQuatNormTolerance, then normalized.
constexpr double kLogQuatNormTolerance = 1e-2;
/// A matrix is accepted when ||M^T M - I||_F <= kLogMatrixTolerance and det M > 0, then replaced
/// by the nearest rotation (KITTI files hold 6 to 9 significant digits).
constexpr double kLogMatrixTolerance = 1e-4;

/// Opens the file `path` names for reading: an open descriptor, the caller's to close. Throws
/// SceneError when it may not or cannot be opened (a scene's data track opens its files through
/// one that keeps them inside the scene's folder: data_track.hpp).
using FileOpener = std::function<int(const std::string& path)>;

/// How to read a file.
struct LogOptions {
  LogFormat format = LogFormat::Tum;
  /// The column spec (JSON text): required for csv, and for npy arrays of N x 4 or with a time
  /// column; empty otherwise.
  std::string columns;
  /// Formats without times (kitti, npy without a time column): a file of one time a line, or
  /// `rate` samples per second (sample i at i / rate). Ignored by formats with times.
  std::string times_file;
  double rate = 0.0;
  /// A repeated time is an error instead of a warning.
  bool strict = false;
  std::size_t max_samples = kMaxLogSamples;
  /// Keep the positions where the format has them; false keeps the rotations only (24 bytes a
  /// sample less: rotviz convert prints no position).
  bool positions = true;
  /// How the log and the times file are opened; empty: open(2) of the path as given.
  FileOpener open;
};

/// A log's samples. Invariants: times.size() == rotations.size() == lines.size() >= 1;
/// times[0] == 0 and strictly increasing; every rotation of unit norm with
/// dot(rotations[i-1], rotations[i]) >= 0 (sign-continuous, so a q / -q flip in the file is no
/// jump); positions empty or of the same size.
struct OrientationLog {
  std::string file;
  double t0 = 0.0;            ///< the first sample's time in the file, in seconds
  std::vector<double> times;  ///< seconds from the first sample
  std::vector<so3::Quaternion> rotations;
  std::vector<so3::Vector3> positions;  ///< where the format has them
  std::vector<long> lines;              ///< the source line (npy: row, 1-based) of each sample
  std::vector<std::string> warnings;    ///< one line each, naming the file
};

/// Reads `path` in `opt.format`. Throws SceneError, one line naming the file, the line (or row)
/// and what is wrong, for anything that is not a valid log (see the docs' list), or when the
/// file cannot be read. Memory is proportional to the samples kept, not to the file's size.
OrientationLog read_orientation_log(const std::string& path, const LogOptions& opt);

/// The rotations of an array log's rows: quaternions [w, x, y, z] (4 values a row), row-major
/// matrices (9) or rotation vectors in radians (3).
enum class ArrayRows { quat, matrix, rotvec };

/// A log held in arrays (the Python module's rotviz.track): `count` samples, times[i] in seconds
/// (any origin: t0 = times[0]) and row i at rows + i * width, read as the .npy reader reads a row
/// with a time column: every value finite, quaternions within kLogQuatNormTolerance, matrices
/// within kLogMatrixTolerance of a rotation, times increasing (a repeat dropped with a warning, an
/// error when `strict`), at most kMaxLogSamples. `name` names the log in its messages ("track",
/// "tracks['imu']"), each sample by its 0-based index. Throws SceneError.
OrientationLog array_log(const std::string& name, const double* times, const double* rows,
                         std::size_t count, ArrayRows kind, bool strict = false);

/// "tum", "euroc", ... to a format; nullopt for anything else ("auto" included).
std::optional<LogFormat> parse_log_format(const std::string& name);

/// Checks a column spec (LogOptions::columns) for `format` without reading a file: throws
/// SceneError ("--columns: ...") when it is malformed. (For a command line's usage errors.)
void check_log_columns(const std::string& columns, LogFormat format);

/// The format of `path` guessed from its extension and first line (for --format auto). Throws
/// SceneError when it cannot tell, or when the guess would be a quaternion order (a plain CSV or
/// .npy file without `columns`).
LogFormat guess_log_format(const std::string& path, const LogOptions& opt);

/// The rotation at `t` seconds from the first sample: slerp between the two neighbouring samples
/// (the shorter arc, as the log is sign-continuous), rotations.front() before 0 and
/// rotations.back() after the last time. Precondition: `log` satisfies its invariants, t finite.
so3::Quaternion sample_at(const OrientationLog& log, double t);

}  // namespace rotviz::scene
