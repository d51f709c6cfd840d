#pragma once
// A scene's timeline: how many frames at what rate, and keyframed tracks that animate
// parameters (the camera's among them) or define named rotations that elements reference with
// {"track": NAME}. The JSON form (docs/timeline.md):
//   "timeline": {"frames": E | "duration": E, "fps": 30, "loop": false, "still": E,
//                "tracks": [TRACK, ...]}
//   TRACK := {"parameter": NAME | "camera": "azimuth"|"elevation"|"distance"|"fov"|"target",
//             "interpolation": "linear"|"ease"|"step", "keys": [[SECONDS, VALUE], ...]}
//          | {"rotation": NAME, "interpolation": "slerp"|"angular_velocity"|"euler:SEQ"|"step",
//             "ease": false, "turns": 0, "keys": [[SECONDS, ROTATION], ...]}
//          | {"rotation": NAME, "data": {"file": F, ...}}   (a recorded log: data_track.hpp)
// "duration": "data" makes the timeline as long as the data tracks (the latest last sample).
// Key times are seconds (the variable `time`), constant and strictly increasing; before the
// first key a track holds the first value, after the last the last.
#include "scene/data_track.hpp"
#include "scene/expression.hpp"
#include "scene/field_table.hpp"
#include "scene/parameter.hpp"
#include "scene/rotation_spec.hpp"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotviz::scene {

/// How a parameter track (and the time of a rotation track) moves between two keys.
enum class Easing { linear, ease, step };

struct ParameterTrack {
  std::string where;      // "f.json.timeline.tracks[0]", for error messages
  std::string parameter;  // a declared parameter, or camera.NAME
  ParameterType type = ParameterType::number;
  std::string interpolation;  // as written (or the default), for `rotviz describe`
  Easing easing = Easing::linear;
  std::vector<double> times;       // seconds, strictly increasing
  std::vector<Expression> values;  // over the parameters (a key may read its own parameter)
};

/// The path between two rotation keys R0, R1 (see TrackValues::rotation).
enum class RotationPath { slerp, angular_velocity, euler, step };

struct RotationTrack {
  std::string where;
  std::string name;
  std::string interpolation;  // as written (or the default)
  RotationPath path = RotationPath::slerp;
  bool ease = false;     // the segment's time goes through smoothstep
  int turns = 0;         // angular_velocity: extra full turns per segment
  std::string sequence;  // euler: "ZYZ", …
  std::vector<double> times;
  std::vector<RotationSpec> values;
  /// A recorded log's samples instead of keys (times and values empty; path slerp).
  std::shared_ptr<const DataTrack> data;
};

struct Timeline {
  Expression frames = Expression::constant(1);  // frame count, ≥ 1
  /// Seconds instead of frames: round(duration · fps) frames for a loop, one more otherwise
  /// (the last frame shows t = 1 at time = duration).
  std::optional<Expression> duration;
  double fps = 30.0;
  /// A loop ends where it began, so t = frame / frames; otherwise t = frame / (frames − 1)
  /// reaches 1 on the last frame.
  bool loop = false;
  Expression still = Expression::constant(0.0);  // the time t of the still figure, in [0, 1]
  std::vector<ParameterTrack> parameter_tracks;
  std::vector<RotationTrack> rotation_tracks;
};

/// Reads the "timeline" block; `parameters` are the scene's (camera ones included), which the
/// parameter tracks must name. Throws SceneError naming the place: unknown keys, unsorted or
/// non-constant key times, wrong types, unknown or choice parameters, duplicate tracks.
/// `files` opens the logs of data tracks.
Timeline parse_timeline(const nlohmann::json& j, const std::string& where,
                        const std::vector<ParameterSpec>& parameters, const DataFiles& files);

/// The largest number of keys in one track, and of extra turns in one segment.
constexpr std::size_t kMaxTrackKeys = 10000;
constexpr int kMaxTurns = 1000;

/// The fields of the timeline block and of its two kinds of track (tables "timeline",
/// "parameter_track", "rotation_track").
const FieldTable& timeline_fields();
const FieldTable& parameter_track_fields();
const FieldTable& rotation_track_fields();

/// The tracks' key values evaluated for one set of parameter values, ready to interpolate.
class TrackValues {
 public:
  /// Evaluates every key; throws SceneError naming the key (a value outside the parameter's
  /// range, a bad rotation, turns about an undefined axis).
  TrackValues(const Timeline& timeline, const ParameterSet& params);

  /// The value of parameter `name` at `seconds`, or nothing when no track animates it.
  /// linear: v0 + u (v1 − v0) with u = (s − s0) / (s1 − s0) in [0, 1]; ease: the same with u
  /// replaced by the cubic smoothstep 3u² − 2u³ (zero velocity at both keys; Perlin's
  /// "smoothstep", the Hermite cubic with zero end tangents); step: v0 until the next key.
  /// Vectors component-wise; integers rounded to the nearest whole number; booleans step.
  std::optional<Value> parameter(const std::string& name, double seconds) const;

  /// Rotation track `name` at `seconds`, or nothing when there is no such track. Between keys
  /// R0 (quaternion q0) and R1 (q1), with u as above (smoothstep when the track eases):
  /// - slerp: q0 (q0⁻¹ q1)^u on the shorter arc (so3::slerp; Shoemake 1985);
  /// - angular_velocity: R0 exp(u ω̂) with ω = log(R0ᵀ R1) + 2π k ω/|ω| for `turns` = k: a
  ///   constant body-frame angular velocity ω / (s1 − s0). For k = 0, |ω| ≤ π and this is the
  ///   same geodesic at the same speed as slerp (the two agree to rounding); k > 0 turns the
  ///   long way round k more times, which slerp cannot express. At |ω| = π exactly the two may
  ///   pick opposite senses (log and slerp each choose one of ±ω).
  /// - euler: the angles of the sequence interpolated linearly, R = euler_to_matrix(a(u)): a key
  ///   written as {"euler": …} in the same sequence keeps its own angles (its branch and
  ///   winding); any other key uses the canonical angles of matrix_to_euler. The endpoints are
  ///   R0 and R1, but the path between is not the geodesic (the lecture's point).
  /// - step: R0 until the next key.
  std::optional<Eigen::Matrix3d> rotation(const std::string& name, double seconds) const;

  /// An expression variable at `seconds`: an animated parameter's value, or for
  /// rotation_track_variable(NAME) the rotation vector log R of that track; nothing otherwise.
  std::optional<Value> variable(const std::string& name, double seconds) const;

  /// The samples of rotation track `name` when it is a data track, else nullptr.
  const DataTrack* data(const std::string& name) const;

 private:
  struct ParameterKeys {
    const ParameterTrack* track;
    std::vector<Value> values;
  };
  struct RotationKeys {
    const RotationTrack* track;
    std::vector<Eigen::Matrix3d> matrices;
    std::vector<Eigen::Vector3d> omegas;  // angular_velocity: segment i's ω
    std::vector<Eigen::Vector3d> angles;  // euler: each key's angles
  };
  std::map<std::string, ParameterKeys> parameters_;
  std::map<std::string, RotationKeys> rotations_;
};

/// The name under which an element's {"track": NAME} rotation reads the track's current value
/// from the expression variables, as a rotation vector: no expression can spell it (':').
std::string rotation_track_variable(const std::string& name);

}  // namespace rotviz::scene
