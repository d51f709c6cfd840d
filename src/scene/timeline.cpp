#include "scene/timeline.hpp"

#include "scene/did_you_mean.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "so3/error.hpp"
#include "so3/euler.hpp"
#include "so3/exp_log.hpp"
#include "so3/quaternion.hpp"
#include "so3/so3.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

namespace rotviz::scene {
namespace {

using nlohmann::json;

constexpr const char* kRotationTrackPrefix = "rotation:";  // ':' is in no expression name
constexpr const char* kCameraTracks[] = {"azimuth", "elevation", "distance", "fov", "target"};

/// Below this angle between two keys an angular_velocity track has no axis to add turns about
/// (log's axis v/|v| is then dominated by rounding; kQuatLogSmallNorm in quaternion.hpp).
constexpr double kTurnsMinAngle = 1e-8;

std::string index(const std::string& where, const char* key, std::size_t i) {
  return where + "." + key + "[" + std::to_string(i) + "]";
}

std::string text(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", v);
  return s;
}

std::string string_member(const json& j, const char* key, const std::string& where) {
  const json& v = require(j, key, where);
  if (!v.is_string() || v.get<std::string>().empty()) {
    throw SceneError(where + "." + key + ": expected a non-empty string");
  }
  return v.get<std::string>();
}

// The keys' times (constant, strictly increasing seconds) and their value JSON, in order.
std::vector<double> parse_key_times(const json& track, const std::string& where,
                                    std::vector<const json*>& values) {
  const json& keys = require(track, "keys", where);
  if (!keys.is_array() || keys.empty()) {
    throw SceneError(where + ".keys: expected a non-empty list of [seconds, value] pairs");
  }
  if (keys.size() > kMaxTrackKeys) {
    throw SceneError(where + ".keys: " + std::to_string(keys.size()) + " keys; at most " +
                     std::to_string(kMaxTrackKeys));
  }
  std::vector<double> times;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string here = index(where, "keys", i);
    const json& k = keys[i];
    if (!k.is_array() || k.size() != 2) throw SceneError(here + ": expected [seconds, value]");
    double s = 0;
    try {
      s = parse_expression(k[0], here + "[0]").scalar(nullptr);
    } catch (const SceneError& e) {
      throw SceneError(here + "[0]: a key time is a constant number of seconds: " +
                       message_after(here + "[0]", e));
    }
    if (!times.empty() && !(s > times.back())) {
      throw SceneError(here + ": key times must increase strictly (" + text(s) + " s after " +
                       text(times.back()) + " s)");
    }
    times.push_back(s);
    values.push_back(&k[1]);
  }
  return times;
}

ParameterTrack parse_parameter_track(const json& t, const std::string& where,
                                     const std::vector<ParameterSpec>& parameters) {
  parameter_track_fields().check(t, where);
  ParameterTrack track;
  track.where = where;
  if (t.contains("camera")) {
    if (t.contains("parameter")) {
      throw SceneError(where + ": a track has \"parameter\" or \"camera\", not both");
    }
    const std::string c = string_member(t, "camera", where);
    if (std::find(std::begin(kCameraTracks), std::end(kCameraTracks), c) ==
        std::end(kCameraTracks)) {
      throw SceneError(where + ".camera: unknown camera track '" + c +
                       "' (allowed: azimuth, elevation, distance, fov, target)");
    }
    track.parameter = "camera." + c;
  } else {
    track.parameter = string_member(t, "parameter", where);
  }
  const auto spec = std::find_if(parameters.begin(), parameters.end(),
                                 [&](const ParameterSpec& p) { return p.name == track.parameter; });
  if (spec == parameters.end()) {
    std::vector<std::string> names;
    for (const ParameterSpec& p : parameters) names.push_back(p.name);
    std::string hint;
    for (const std::string& n : suggestions(track.parameter, names))
      hint += (hint.empty() ? "" : ", ") + n;
    throw SceneError(where + ".parameter: unknown parameter '" + track.parameter + "'" +
                     (hint.empty() ? "" : " (did you mean " + hint + "?)") +
                     "; a track animates a parameter the scene declares");
  }
  track.type = spec->type;
  if (track.type == ParameterType::choice) {
    throw SceneError(
        where + ": parameter '" + track.parameter +
        "' is a choice; tracks animate numbers, angles, integers, booleans and vectors");
  }
  const bool boolean = track.type == ParameterType::boolean;
  const std::string interpolation = t.contains("interpolation")
                                        ? string_member(t, "interpolation", where)
                                        : (boolean ? "step" : "linear");
  track.interpolation = interpolation;
  if (interpolation == "linear") {
    track.easing = Easing::linear;
  } else if (interpolation == "ease") {
    track.easing = Easing::ease;
  } else if (interpolation == "step") {
    track.easing = Easing::step;
  } else {
    throw SceneError(where + ".interpolation: unknown interpolation '" + interpolation +
                     "' (allowed for parameters: linear, ease, step)");
  }
  if (boolean && track.easing != Easing::step) {
    throw SceneError(where + ".interpolation: boolean parameter '" + track.parameter +
                     "' can only step");
  }
  std::vector<const json*> values;
  track.times = parse_key_times(t, where, values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const json& v = *values[i];
    const std::string here = index(where, "keys", i) + "[1]";
    track.values.push_back(v.is_boolean() ? Expression::constant(v.get<bool>() ? 1.0 : 0.0)
                                          : parse_expression(v, here));
  }
  return track;
}

RotationTrack parse_rotation_track(const json& t, const std::string& where,
                                   const DataFiles& files) {
  const FieldTable& fields = rotation_track_fields();
  fields.check(t, where);
  RotationTrack track;
  track.where = where;
  track.name = string_member(t, "rotation", where);
  if (t.contains("data")) {
    for (const char* key : {"keys", "interpolation", "ease", "turns"}) {
      if (t.contains(key)) {
        throw SceneError(where + "." + key + ": a data track's keys are its log's samples, " +
                         "joined by slerp; it takes no \"" + key + "\"");
      }
    }
    track.interpolation = "slerp";
    track.data = read_data_track(t["data"], where + ".data", files);
    return track;
  }
  if (!t.contains("keys")) {
    throw SceneError(where + ": a rotation track needs \"keys\" (or \"data\", a recorded log)");
  }
  const std::string interpolation =
      t.contains("interpolation") ? string_member(t, "interpolation", where)
                                  : *fields.field("interpolation").fallback;
  track.interpolation = interpolation;
  if (interpolation == "slerp") {
    track.path = RotationPath::slerp;
  } else if (interpolation == "angular_velocity") {
    track.path = RotationPath::angular_velocity;
  } else if (interpolation == "step") {
    track.path = RotationPath::step;
  } else if (interpolation.rfind("euler:", 0) == 0) {
    track.path = RotationPath::euler;
    track.sequence = interpolation.substr(6);
    try {
      so3::parse_sequence(track.sequence);
    } catch (const so3::InputError& e) {
      throw SceneError(where + ".interpolation: " + e.what());
    }
  } else {
    throw SceneError(where + ".interpolation: unknown interpolation '" + interpolation +
                     "' (allowed for rotations: slerp, angular_velocity, euler:SEQ such as "
                     "euler:ZYZ, step)");
  }
  if (t.contains("ease")) {
    if (!t["ease"].is_boolean()) throw SceneError(where + ".ease: expected true or false");
    track.ease = t["ease"].get<bool>();
    if (track.ease && track.path == RotationPath::step) {
      throw SceneError(where + ".ease: a step track does not move between keys");
    }
  }
  if (t.contains("turns")) {
    const json& k = t["turns"];
    if (track.path != RotationPath::angular_velocity) {
      throw SceneError(where + ".turns: only an angular_velocity track turns extra times");
    }
    if (!k.is_number_integer() || k.get<long long>() < 0 || k.get<long long>() > kMaxTurns) {
      throw SceneError(where + ".turns: expected a whole number in [0, " +
                       std::to_string(kMaxTurns) + "]");
    }
    track.turns = k.get<int>();
  }
  std::vector<const json*> values;
  track.times = parse_key_times(t, where, values);
  for (std::size_t i = 0; i < values.size(); ++i) {
    track.values.push_back(RotationSpec::parse(*values[i], index(where, "keys", i) + "[1]"));
  }
  return track;
}

// "duration": "data": the latest last sample of the data tracks.
void tracks_done(Timeline& tl, bool data_duration, const std::string& where) {
  if (!data_duration) return;
  double end = 0.0;
  bool any = false;
  for (const RotationTrack& r : tl.rotation_tracks) {
    if (!r.data) continue;
    end = any ? std::max(end, r.data->times.back()) : r.data->times.back();
    any = true;
  }
  if (!any) {
    throw SceneError(where +
                     ".duration: \"data\" takes the length of the data tracks, and "
                     "this timeline has none (a rotation track with \"data\")");
  }
  tl.duration = Expression::constant(end);
}

ParameterValue as_parameter_value(ParameterType type, const Value& v) {
  if ((type == ParameterType::vec3) != v.is_vector) {
    throw SceneError(type == ParameterType::vec3 ? "expected a vector [x, y, z]"
                                                 : "expected a number, not a vector");
  }
  if (type == ParameterType::vec3) return v.vector;
  if (type == ParameterType::boolean) {
    if (v.scalar != 0.0 && v.scalar != 1.0) throw SceneError("expected true or false");
    return v.scalar == 1.0;
  }
  return v.scalar;
}

// The segment [times[i], times[i + 1]] holding `seconds` and the local time u in [0, 1]
// (eased by smoothstep, 0 for a step); u = 0 with i the last key past the end.
struct Position {
  std::size_t i;
  double u;
};
Position locate(const std::vector<double>& times, double seconds, Easing easing) {
  if (seconds <= times.front()) return {0, 0.0};
  if (seconds >= times.back()) return {times.size() - 1, 0.0};
  const auto next = std::upper_bound(times.begin(), times.end(), seconds);
  const std::size_t i = static_cast<std::size_t>(next - times.begin()) - 1;
  const double u = (seconds - times[i]) / (times[i + 1] - times[i]);
  switch (easing) {
    case Easing::linear:
      return {i, u};
    case Easing::ease:
      return {i, u * u * (3.0 - 2.0 * u)};  // smoothstep 3u² − 2u³
    case Easing::step:
      return {i, 0.0};
  }
  return {i, u};
}

}  // namespace

const FieldTable& timeline_fields() {
  static const FieldTable t = [] {
    FieldTable tl{
        "timeline",
        "how many frames at what rate, and keyframed tracks (docs/timeline.md)",
        {Field("frames", FieldKind::scalar, "the frame count (an expression of parameters)")
             .defaults("1")
             .between(1, kMaxFrames),
         Field("duration", FieldKind::scalar, "seconds, instead of frames"),
         Field("fps", FieldKind::scalar, "frames per second").defaults("30").between(0, 240, true),
         Field("loop", FieldKind::flag, "the animation ends where it began").defaults("false"),
         Field("still", FieldKind::scalar, "the time t of the still figure, in [0, 1]")
             .defaults("0"),
         Field("tracks", FieldKind::objects, "parameter tracks and rotation tracks")
             .refers("track")}};
    tl.exclusive = {"frames", "duration"};
    return tl;
  }();
  return t;
}

const FieldTable& parameter_track_fields() {
  static const FieldTable t = [] {
    std::vector<std::string> cameras(std::begin(kCameraTracks), std::end(kCameraTracks));
    FieldTable p{
        "parameter_track",
        "keys that animate a declared parameter or a camera parameter",
        {Field("parameter", FieldKind::text, "the parameter animated").sized(1),
         Field("camera", FieldKind::word, "the camera parameter animated").one_of(cameras),
         Field("interpolation", FieldKind::word,
               "between keys (booleans step; the default for the others is linear)")
             .one_of({"linear", "ease", "step"}),
         Field("keys", FieldKind::keys, "[seconds, value] pairs, times strictly increasing")
             .sized(1, kMaxTrackKeys)
             .of(FieldKind::setting)
             .needed()}};
    p.exclusive = {"parameter", "camera"};
    p.exclusive_required = true;
    return p;
  }();
  return t;
}

const FieldTable& rotation_track_fields() {
  static const FieldTable t = [] {
    std::vector<std::string> paths = {"slerp", "angular_velocity", "step"};
    for (std::string_view seq : so3::all_sequence_names()) paths.push_back("euler:" + std::string(seq));
    FieldTable r{
        "rotation_track",
        "keys that define a named rotation, used as {\"track\": NAME}",
        {Field("rotation", FieldKind::text, "the track's name").sized(1).needed(),
         Field("interpolation", FieldKind::word, "the path between keys")
             .one_of(paths)
             .defaults("slerp"),
         Field("ease", FieldKind::flag, "the segment's time goes through smoothstep")
             .defaults("false"),
         Field("turns", FieldKind::integer, "angular_velocity: extra full turns per segment")
             .between(0, kMaxTurns)
             .defaults("0"),
         Field("keys", FieldKind::keys, "[seconds, rotation] pairs, times strictly increasing")
             .sized(1, kMaxTrackKeys)
             .of(FieldKind::rotation),
         Field("data", FieldKind::object, "a recorded log whose samples are the keys")
             .refers("data_track")}};
    r.exclusive = {"keys", "data"};
    r.exclusive_required = true;
    return r;
  }();
  return t;
}

Timeline parse_timeline(const json& t, const std::string& where,
                        const std::vector<ParameterSpec>& parameters, const DataFiles& files) {
  const FieldTable& fields = timeline_fields();
  fields.check(t, where);
  Timeline tl;
  tl.frames = fields.expression(t, "frames", where);
  const bool data_duration = t.contains("duration") && t["duration"] == "data";
  if (t.contains("duration") && !data_duration)
    tl.duration = parse_expression(t["duration"], where + ".duration");
  tl.fps = constant_scalar(t, "fps", fields.field("fps").fallback->c_str(), where);
  // The table's range holds for a number written as one; an expression's value is checked here.
  const Field& fps = fields.field("fps");
  if (!(tl.fps > *fps.minimum && tl.fps <= *fps.maximum)) {
    throw SceneError(where + ".fps: '" + t["fps"].get<std::string>() + "' is " +
                     std::to_string(tl.fps) + ", outside (0, 240]");
  }
  tl.loop = fields.flag(t, "loop");
  tl.still = fields.expression(t, "still", where);
  if (data_duration) tl.duration = Expression::constant(0.0);  // set below, after the tracks
  if (!t.contains("tracks")) {
    tracks_done(tl, data_duration, where);
    return tl;
  }
  const json& tracks = t["tracks"];
  if (!tracks.is_array()) throw SceneError(where + ".tracks: expected a list of tracks");
  std::set<std::string> animated, rotations;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const std::string here = index(where, "tracks", i);
    const json& track = tracks[i];
    if (!track.is_object()) throw SceneError(here + ": expected an object");
    if (track.contains("rotation")) {
      tl.rotation_tracks.push_back(parse_rotation_track(track, here, files));
      if (!rotations.insert(tl.rotation_tracks.back().name).second) {
        throw SceneError(here + ": rotation track '" + tl.rotation_tracks.back().name +
                         "' is defined twice");
      }
    } else if (track.contains("parameter") || track.contains("camera")) {
      tl.parameter_tracks.push_back(parse_parameter_track(track, here, parameters));
      if (!animated.insert(tl.parameter_tracks.back().parameter).second) {
        throw SceneError(here + ": parameter '" + tl.parameter_tracks.back().parameter +
                         "' already has a track");
      }
    } else {
      throw SceneError(here +
                       ": a track has \"parameter\" or \"camera\" (it animates a value) "
                       "or \"rotation\" (it defines a named rotation)");
    }
  }
  tracks_done(tl, data_duration, where);
  return tl;
}

TrackValues::TrackValues(const Timeline& timeline, const ParameterSet& params) {
  const Variables vars = [&params](const std::string& n) { return params.variable(n); };
  for (const ParameterTrack& track : timeline.parameter_tracks) {
    ParameterKeys keys{&track, {}};
    const auto& specs = params.specs();
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParameterSpec& p) {
      return p.name == track.parameter;
    });
    for (std::size_t i = 0; i < track.values.size(); ++i) {
      try {
        const Value v = track.values[i].evaluate(vars);
        check_value(*spec, as_parameter_value(track.type, v));
        keys.values.push_back(v);
      } catch (const SceneError& e) {
        throw placed(index(track.where, "keys", i) + "[1]", e);
      }
    }
    parameters_.emplace(track.parameter, std::move(keys));
  }
  for (const RotationTrack& track : timeline.rotation_tracks) {
    RotationKeys keys{&track, {}, {}, {}};
    if (track.data) {  // its samples are read where they are (data()), not copied per frame
      rotations_.emplace(track.name, std::move(keys));
      continue;
    }
    for (std::size_t i = 0; i < track.values.size(); ++i) {
      const RotationSpec& spec = track.values[i];
      try {
        keys.matrices.push_back(spec.evaluate(vars, params));
        if (track.path != RotationPath::euler) continue;
        const so3::Sequence seq = so3::parse_sequence(track.sequence);
        const bool own = spec.kind == RotationSpec::Kind::euler && spec.sequence == track.sequence;
        keys.angles.push_back(own ? Eigen::Vector3d(spec.numbers[0].scalar(vars),
                                                    spec.numbers[1].scalar(vars),
                                                    spec.numbers[2].scalar(vars))
                                  : so3::matrix_to_euler(keys.matrices.back(), seq).canonical);
      } catch (const SceneError& e) {
        throw placed(index(track.where, "keys", i) + "[1]", e);
      }
    }
    for (std::size_t i = 0;
         track.path == RotationPath::angular_velocity && i + 1 < keys.matrices.size(); ++i) {
      Eigen::Vector3d omega =
          so3::log(so3::compose(so3::inverse(keys.matrices[i]), keys.matrices[i + 1]));
      const double angle = omega.norm();
      if (track.turns > 0) {
        if (angle < kTurnsMinAngle) {
          throw SceneError(index(track.where, "keys", i + 1) +
                           ": the same rotation as the key before, so \"turns\" has no axis to "
                           "turn about");
        }
        omega *= (angle + 2.0 * M_PI * track.turns) / angle;
      }
      keys.omegas.push_back(omega);
    }
    rotations_.emplace(track.name, std::move(keys));
  }
}

std::optional<Value> TrackValues::parameter(const std::string& name, double seconds) const {
  const auto it = parameters_.find(name);
  if (it == parameters_.end()) return std::nullopt;
  const ParameterKeys& k = it->second;
  const Position p = locate(k.track->times, seconds, k.track->easing);
  if (p.u == 0.0) return k.values[p.i];
  const Value& a = k.values[p.i];
  const Value& b = k.values[p.i + 1];
  if (a.is_vector) return Value::of(Eigen::Vector3d((1.0 - p.u) * a.vector + p.u * b.vector));
  const double v = (1.0 - p.u) * a.scalar + p.u * b.scalar;
  return Value::of(k.track->type == ParameterType::integer ? std::round(v) : v);
}

std::optional<Eigen::Matrix3d> TrackValues::rotation(const std::string& name,
                                                     double seconds) const {
  const auto it = rotations_.find(name);
  if (it == rotations_.end()) return std::nullopt;
  const RotationKeys& k = it->second;
  const RotationTrack& track = *k.track;
  if (track.data) return so3::to_matrix(track.data->at(seconds));
  const Easing easing = track.path == RotationPath::step ? Easing::step
                        : track.ease                     ? Easing::ease
                                                         : Easing::linear;
  const Position p = locate(track.times, seconds, easing);
  if (p.u == 0.0) return k.matrices[p.i];
  switch (track.path) {
    case RotationPath::slerp:
      return so3::to_matrix(so3::slerp(so3::from_matrix(k.matrices[p.i]),
                                       so3::from_matrix(k.matrices[p.i + 1]), p.u, true));
    case RotationPath::angular_velocity:
      return so3::compose(k.matrices[p.i], so3::exp(p.u * k.omegas[p.i]));
    case RotationPath::euler:
      return so3::euler_to_matrix((1.0 - p.u) * k.angles[p.i] + p.u * k.angles[p.i + 1],
                                  so3::parse_sequence(track.sequence));
    case RotationPath::step:
      break;
  }
  return k.matrices[p.i];
}

std::optional<Value> TrackValues::variable(const std::string& name, double seconds) const {
  if (parameters_.empty() && rotations_.empty()) return std::nullopt;  // most scenes: no cost
  if (std::optional<Value> v = parameter(name, seconds)) return v;
  const std::size_t n = std::strlen(kRotationTrackPrefix);
  if (name.compare(0, n, kRotationTrackPrefix) != 0) return std::nullopt;
  const std::optional<Eigen::Matrix3d> r = rotation(name.substr(n), seconds);
  if (!r) return std::nullopt;
  return Value::of(so3::log(*r));
}

const DataTrack* TrackValues::data(const std::string& name) const {
  const auto it = rotations_.find(name);
  return it == rotations_.end() ? nullptr : it->second.track->data.get();
}

std::string rotation_track_variable(const std::string& name) {
  return kRotationTrackPrefix + name;
}

}  // namespace rotviz::scene
