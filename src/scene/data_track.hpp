#pragma once
// A recorded log as a rotation track (issue 25; docs/recorded-orientations.md): the timeline track
//   {"rotation": NAME, "data": {"file": F, "format": "auto", "columns": {...}, "times": F,
//    "rate": HZ, "strict": false, "window": [FROM, TO], "zero": true, "scale": 1, "offset": 0}}
// (or "array": NAME instead of "file" and its reading options: a log held in memory, the Python
// module's rotviz.track; or "samples": [[s, w, x, y, z], ...], the track's own samples written
// in, as a rendered figure's record holds them) has the log's samples as its keys, read once when the scene is read. A log time τ (seconds
// from the log's first sample) within the window becomes the track time
//   s = scale · (τ − FROM) + offset    ("zero": true, the default: the window starts at 0)
//   s = scale · (t0 + τ) + offset      ("zero": false: the file's own times, t0 its first)
// and the track's rotation at s is the slerp between the two neighbouring samples (the shorter
// arc: the log is sign-continuous, orientation_log.hpp). The files a scene names are opened
// through DataFiles::open, which keeps them inside the scene's folder (a scene from a stranger
// reads nothing else). No GL.
#include "scene/field_table.hpp"
#include "scene/orientation_log.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rotviz::scene {

/// How the files a scene's data tracks name are reached.
struct DataFiles {
  /// Opens a file the scene names (relative to the scene's folder, confined to it). Empty: the
  /// scene has no folder (JSON given as text), and a data track is refused with `refusal`.
  FileOpener open;
  std::string refusal = "this scene has no folder to read a data file from";
  /// When not empty, every data track reads this file instead of the one it names, in format
  /// auto and without the track's columns and times (`rotviz render PRESET --data FILE`); opened
  /// with open(2): the user named it on the command line.
  std::string given;
  /// Logs held in memory (the Python module's tracks=), by the name a data block's "array" gives.
  std::map<std::string, std::shared_ptr<const OrientationLog>> arrays;
  /// When set, every data track reads this log instead of the one it names (the Python module's
  /// data=, as `given` is --data); takes precedence over `given`.
  std::shared_ptr<const OrientationLog> given_log;
};

/// A log's samples on the track's time axis. Invariants: times.size() == rotations.size() >= 1,
/// times strictly increasing, rotations unit and sign-continuous (dot of neighbours >= 0).
struct DataTrack {
  std::string file;  ///< as the scene names it (or --data, or the array's name)
  std::vector<double> times;
  std::vector<so3::Quaternion> rotations;
  std::vector<std::string> warnings;  ///< the log's (repeated times), one line each

  /// The rotation at track time `s`: rotations.front() before the first sample,
  /// rotations.back() after the last, otherwise slerp(q_i, q_{i+1}, (s − s_i) / (s_{i+1} − s_i))
  /// with s_i <= s < s_{i+1} (so3::slerp, the shorter arc). Precondition: s finite.
  so3::Quaternion at(double s) const;
  /// The samples with s0 < times[i] < s1, as the index range [first, last).
  std::pair<std::size_t, std::size_t> inside(double s0, double s1) const;
};

/// The fields of the "data" block (table "data_track").
const FieldTable& data_track_fields();

/// The data block {"samples": [[s, w, x, y, z], ...]} that holds `track`'s samples as they are
/// (numbers in their shortest round-trip form): read back, it is the same track, bit for bit.
/// A figure's record writes it so that a figure drawn from a log replays without the log.
nlohmann::json samples_block(const DataTrack& track);

/// Reads the "data" block `j` at `where` and its log. Throws SceneError naming the place (a
/// field) or, for the log itself, the file and its line (orientation_log.hpp).
std::shared_ptr<const DataTrack> read_data_track(const nlohmann::json& j, const std::string& where,
                                                 const DataFiles& files);

}  // namespace rotviz::scene
