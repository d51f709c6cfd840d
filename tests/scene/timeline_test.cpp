// The timeline's duration and tracks: parameter tracks (linear, ease, step), camera tracks,
// rotation tracks (slerp, constant angular velocity, linear Euler angles, step) against
// independent computations with Eigen's own quaternions and angle-axis, elements that reference
// a track, and one clear error for each kind of bad track.
#include "scene/timeline.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error_of.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace rotviz::scene {
namespace {

// A scene with parameters a (number), n (integer), v (vec3), on (boolean), pick (choice) and
// the given timeline JSON.
SceneDescription with_timeline(const std::string& timeline, const std::string& elements = "[]") {
  return parse_scene(R"({"name": "tl", "parameters": [
      {"name": "a", "type": "number", "default": 0, "min": -100, "max": 100},
      {"name": "n", "type": "integer", "default": 0},
      {"name": "v", "type": "vec3", "default": [0, 0, 0]},
      {"name": "on", "type": "boolean", "default": false},
      {"name": "pick", "type": "choice", "default": "p", "choices": ["p", "q"]}],
    "timeline": )" + timeline +
                         R"(, "elements": )" + elements + "}",
                     "tl.json");
}

double number_at(const SceneDescription& d, const ParameterSet& p, const char* name, double s) {
  return TrackValues(d.timeline, p).parameter(name, s)->scalar;
}

TEST(TimelineDuration, FramesFromSecondsIncludeBothEndsUnlessLooping) {
  const SceneDescription once = with_timeline(R"({"duration": 4, "fps": 30})");
  EXPECT_EQ(frame_count(once, ParameterSet(once.parameters)), 121);  // t = 1 at 4 s
  const SceneDescription loop = with_timeline(R"({"duration": 4, "fps": 30, "loop": true})");
  EXPECT_EQ(frame_count(loop, ParameterSet(loop.parameters)), 120);
  const SceneDescription param = with_timeline(R"({"duration": "a", "fps": 10})");
  ParameterSet p(param.parameters);
  p.set("a=2.5", false);
  EXPECT_EQ(frame_count(param, p), 26);
  p.set("a=0", false);
  EXPECT_TRUE(contains(error_of([&] { frame_count(param, p); }), "duration must be positive"));
  EXPECT_TRUE(contains(error_of([] { with_timeline(R"({"duration": 2, "frames": 3})"); }),
                       "tl.json.timeline: give \"frames\" or \"duration\", not both"));
}

TEST(ParameterTrack, LinearEaseAndStepBetweenKeysHoldOutside) {
  const SceneDescription d = with_timeline(R"({"duration": 4, "tracks": [
      {"parameter": "a", "keys": [[1, 10], [3, 50]]}]})");
  const ParameterSet p(d.parameters);
  EXPECT_DOUBLE_EQ(number_at(d, p, "a", 0.0), 10.0);  // before the first key: held
  EXPECT_DOUBLE_EQ(number_at(d, p, "a", 1.5), 20.0);  // u = 1/4: 10 + 40/4
  EXPECT_DOUBLE_EQ(number_at(d, p, "a", 3.0), 50.0);
  EXPECT_DOUBLE_EQ(number_at(d, p, "a", 9.0), 50.0);  // after the last: held

  const SceneDescription e = with_timeline(R"({"duration": 4, "tracks": [
      {"parameter": "a", "interpolation": "ease", "keys": [[1, 10], [3, 50]]}]})");
  // u = 1/4: smoothstep 3/16 − 2/64 = 0.15625.
  EXPECT_DOUBLE_EQ(number_at(e, p, "a", 1.5), 10.0 + 40.0 * 0.15625);
  EXPECT_DOUBLE_EQ(number_at(e, p, "a", 2.0), 30.0);  // symmetric about the middle

  const SceneDescription s = with_timeline(R"({"duration": 4, "tracks": [
      {"parameter": "a", "interpolation": "step", "keys": [[1, 10], [3, 50]]}]})");
  EXPECT_DOUBLE_EQ(number_at(s, p, "a", 2.999), 10.0);
  EXPECT_DOUBLE_EQ(number_at(s, p, "a", 3.0), 50.0);
}

TEST(ParameterTrack, EaseHasZeroVelocityAtTheKeys) {
  const SceneDescription e = with_timeline(R"({"duration": 4, "tracks": [
      {"parameter": "a", "interpolation": "ease", "keys": [[0, 0], [2, 1]]}]})");
  const ParameterSet p(e.parameters);
  const double h = 1e-4;
  EXPECT_LT(number_at(e, p, "a", h) / h, 1e-3);  // slope 6u(1 − u) → 0 at u = 0
  EXPECT_LT((1 - number_at(e, p, "a", 2 - h)) / h, 1e-3);
  EXPECT_NEAR((number_at(e, p, "a", 1 + h) - number_at(e, p, "a", 1 - h)) / (2 * h), 0.75, 1e-6);
}

TEST(ParameterTrack, VectorsIntegersBooleansAndKeysThatReadTheirParameter) {
  const SceneDescription d = with_timeline(R"({"duration": 2, "tracks": [
      {"parameter": "v", "keys": [[0, [0, 0, 0]], [2, [2, -4, "a"]]]},
      {"parameter": "n", "keys": [[0, 0], [2, 3]]},
      {"parameter": "on", "keys": [[0, false], [1, true]]},
      {"parameter": "a", "keys": [[0, 0], [2, "a"]]}]})");
  ParameterSet p(d.parameters);
  p.set("a=8", false);
  const TrackValues tv(d.timeline, p);
  EXPECT_EIGEN_NEAR(tv.parameter("v", 0.5)->vector, Eigen::Vector3d(0.5, -1, 2), 1e-15);
  EXPECT_DOUBLE_EQ(tv.parameter("n", 0.5)->scalar, 1.0);    // 0.75 rounded
  EXPECT_DOUBLE_EQ(tv.parameter("n", 1.0)->scalar, 2.0);    // 1.5 rounded away from zero
  EXPECT_DOUBLE_EQ(tv.parameter("on", 0.99)->scalar, 0.0);  // booleans step
  EXPECT_DOUBLE_EQ(tv.parameter("on", 1.0)->scalar, 1.0);
  EXPECT_DOUBLE_EQ(tv.parameter("a", 2.0)->scalar, 8.0);  // the --set value is the last key
  EXPECT_FALSE(tv.parameter("pick", 1.0));
}

TEST(ParameterTrack, ElementsAndTheCameraSeeTheAnimatedValues) {
  const SceneDescription d = with_timeline(
      R"({"duration": 2, "fps": 2, "tracks": [
          {"parameter": "a", "keys": [[0, 1], [2, 3]]},
          {"camera": "azimuth", "keys": [[0, 0], [2, "pi"]]},
          {"camera": "distance", "interpolation": "ease", "keys": [[0, 4], [2, 8]]},
          {"camera": "target", "keys": [[0, [0, 0, 0]], [2, [0, 0, 1]]]}]})",
      R"([{"type": "sphere", "radius": "a"}])");
  const ParameterSet p(d.parameters);
  ASSERT_EQ(frame_count(d, p), 5);
  const Scene s = evaluate(d, p, 1);  // 0.5 s: u = 1/4
  EXPECT_DOUBLE_EQ(std::get<Sphere>(s.primitives.at(0)).radius, 1.5);
  EXPECT_DOUBLE_EQ(s.camera.azimuth, M_PI / 4);
  EXPECT_DOUBLE_EQ(s.camera.distance, 4 + 4 * 0.15625);
  EXPECT_EIGEN_NEAR(s.camera.target, Eigen::Vector3d(0, 0, 0.25), 1e-15);
  EXPECT_DOUBLE_EQ(evaluate(d, p, 4).camera.azimuth, M_PI);
  EXPECT_DOUBLE_EQ(s.camera.elevation, p.number("camera.elevation"));  // no track: the parameter
}

// Two rotations as Eigen quaternions, and the same as scene JSON.
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 0, 0)));
const Eigen::Quaterniond kQ1(Eigen::AngleAxisd(2.2, Eigen::Vector3d(1, 2, 3).normalized()) * kQ0);
std::string quat_json(const Eigen::Quaterniond& q) {
  char s[160];
  std::snprintf(s, sizeof s, R"({"quat": [%.17g, %.17g, %.17g, %.17g]})", q.w(), q.x(), q.y(),
                q.z());
  return s;
}
SceneDescription rotation_scene(const std::string& interpolation, const std::string& extra = "") {
  return with_timeline(R"({"duration": 2, "tracks": [{"rotation": "body", "interpolation": ")" +
                       interpolation + "\"" + extra + R"(, "keys": [[0, )" + quat_json(kQ0) +
                       "], [2, " + quat_json(kQ1) + "]]}]}");
}
Eigen::Matrix3d rotation_at(const SceneDescription& d, double s) {
  return *TrackValues(d.timeline, ParameterSet(d.parameters)).rotation("body", s);
}
double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(RotationTrack, SlerpFollowsEigensSlerp) {
  const SceneDescription d = rotation_scene("slerp");
  for (double u : {0.0, 0.1, 0.5, 0.93, 1.0}) {
    EXPECT_EIGEN_NEAR(rotation_at(d, 2 * u), kQ0.slerp(u, kQ1).toRotationMatrix(), 1e-14) << u;
  }
  const SceneDescription eased = rotation_scene("slerp", R"(, "ease": true)");
  EXPECT_EIGEN_NEAR(rotation_at(eased, 0.5), kQ0.slerp(0.15625, kQ1).toRotationMatrix(), 1e-14);
}

TEST(RotationTrack, AngularVelocityIsSlerpsPathUnlessItTurnsMore) {
  const SceneDescription d = rotation_scene("angular_velocity");
  for (double u : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    EXPECT_EIGEN_NEAR(rotation_at(d, 2 * u), kQ0.slerp(u, kQ1).toRotationMatrix(), 1e-14) << u;
  }
  // One extra turn: R0 Rot(u, s (θ + 2π)) with θ, u the angle and axis of R0ᵀ R1.
  const Eigen::AngleAxisd rel(kQ0.conjugate() * kQ1);
  const SceneDescription turns = rotation_scene("angular_velocity", R"(, "turns": 1)");
  for (double s : {0.25, 0.5, 0.75}) {
    const Eigen::Matrix3d expected =
        kQ0.toRotationMatrix() *
        Eigen::AngleAxisd(s * (rel.angle() + 2 * M_PI), rel.axis()).toRotationMatrix();
    EXPECT_EIGEN_NEAR(rotation_at(turns, 2 * s), expected, 1e-13) << s;
  }
  EXPECT_EIGEN_NEAR(rotation_at(turns, 2), kQ1.toRotationMatrix(), 1e-14);
  EXPECT_GT(angle_between(rotation_at(turns, 1), rotation_at(d, 1)), 3.0);  // the other way round
}

TEST(RotationTrack, LinearEulerAnglesShareTheEndpointsButNotTheMidpoint) {
  // Keys given in the track's own sequence keep their angles: a(u) = (1 − u) a0 + u a1.
  const SceneDescription d = with_timeline(R"({"duration": 2, "tracks": [
      {"rotation": "body", "interpolation": "euler:ZYZ",
       "keys": [[0, {"euler": {"seq": "ZYZ", "angles": [0.2, 0.5, -0.3]}}],
                [2, {"euler": {"seq": "ZYZ", "angles": [1.4, 1.9, 0.8]}}]]},
      {"rotation": "geodesic",
       "keys": [[0, {"euler": {"seq": "ZYZ", "angles": [0.2, 0.5, -0.3]}}],
                [2, {"euler": {"seq": "ZYZ", "angles": [1.4, 1.9, 0.8]}}]]}]})");
  auto zyz = [](double a, double b, double c) {
    return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
  };
  const Eigen::Quaterniond q0(zyz(0.2, 0.5, -0.3)), q1(zyz(1.4, 1.9, 0.8));
  const TrackValues tv(d.timeline, ParameterSet(d.parameters));
  EXPECT_EIGEN_NEAR(*tv.rotation("body", 0), *tv.rotation("geodesic", 0), 1e-14);
  EXPECT_EIGEN_NEAR(*tv.rotation("body", 2), *tv.rotation("geodesic", 2), 1e-14);
  const Eigen::Matrix3d euler_mid = zyz(0.8, 1.2, 0.25);
  const Eigen::Matrix3d slerp_mid = q0.slerp(0.5, q1).toRotationMatrix();
  EXPECT_EIGEN_NEAR(*tv.rotation("body", 1), euler_mid, 1e-14);
  EXPECT_EIGEN_NEAR(*tv.rotation("geodesic", 1), slerp_mid, 1e-14);
  const double apart = angle_between(euler_mid, slerp_mid);  // Eigen's own computation
  EXPECT_GT(apart, 0.05);
  EXPECT_NEAR(angle_between(*tv.rotation("body", 1), *tv.rotation("geodesic", 1)), apart, 1e-12);
}

TEST(RotationTrack, EulerKeysInOtherFormsUseTheirCanonicalAnglesAndStepHolds) {
  const SceneDescription d = rotation_scene("euler:xyz");
  EXPECT_EIGEN_NEAR(rotation_at(d, 0), kQ0.toRotationMatrix(), 1e-14);
  EXPECT_EIGEN_NEAR(rotation_at(d, 2), kQ1.toRotationMatrix(), 1e-14);
  const SceneDescription step = rotation_scene("step");
  EXPECT_EIGEN_NEAR(rotation_at(step, 1.99), kQ0.toRotationMatrix(), 1e-14);
  EXPECT_EIGEN_NEAR(rotation_at(step, 2), kQ1.toRotationMatrix(), 1e-14);
}

TEST(RotationTrack, ElementsAndTrailsReadTheTrackAtTheirTime) {
  const SceneDescription d = with_timeline(
      R"({"duration": 2, "fps": 2, "tracks": [{"rotation": "body",
          "keys": [[0, "identity"], [2, {"axis_angle": {"axis": [0, 0, 1], "angle": 2}}]]}]})",
      R"([{"type": "frame", "rotation": {"track": "body"}},
          {"type": "trail", "rotation": {"track": "body"}, "point": [1, 0, 0], "samples": 5}])");
  const ParameterSet p(d.parameters);
  const Scene s = evaluate(d, p, 2);  // 1 s: Rot(z, 1)
  const Arrow& x = std::get<Arrow>(s.primitives.at(0));
  EXPECT_EIGEN_NEAR(x.vector, Eigen::Vector3d(std::cos(1.0), std::sin(1.0), 0), 1e-14);
  const Tube& trail = std::get<Tube>(s.primitives.at(3));  // τ from 0 to t = 1/2 in 5 samples
  ASSERT_EQ(trail.points.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const double angle = 2.0 * (0.5 * i / 4);  // the track at τ · 2 s
    EXPECT_EIGEN_NEAR(trail.points[i], Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 1e-14);
  }
  const SceneDescription missing =
      with_timeline(R"({"frames": 1})", R"([{"type": "frame", "rotation": {"track": "bdy"}}])");
  EXPECT_TRUE(contains(error_of([&] { evaluate(missing, ParameterSet(missing.parameters), 0); }),
                       "tl.json.elements[0]: no rotation track 'bdy'"));
}

TEST(TimelineErrors, BadTracksNameThePlace) {
  auto error = [](const std::string& tracks) {
    return error_of([&] { with_timeline(R"({"duration": 1, "tracks": )" + tracks + "}"); });
  };
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[1, 0], [0.5, 1]]}])"),
                       "tl.json.timeline.tracks[0].keys[1]: key times must increase strictly "
                       "(0.5 s after 1 s)"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[1, 0], [1, 1]]}])"),
                       "must increase strictly"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, 0], ["t", 1]]}])"),
                       "tracks[0].keys[1][0]: a key time is a constant number of seconds"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, 0, 1]]}])"),
                       "tracks[0].keys[0]: expected [seconds, value]"));
  EXPECT_TRUE(
      contains(error(R"([{"parameter": "a", "keys": []}])"), "tracks[0].keys: expected 1 to "));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a"}])"), "tracks[0]: missing key 'keys'"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "b", "keys": [[0, 0]]}])"),
                       "tracks[0].parameter: unknown parameter 'b' (did you mean a"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "pick", "keys": [[0, 0]]}])"),
                       "tracks[0]: parameter 'pick' is a choice"));
  EXPECT_TRUE(
      contains(error(R"([{"parameter": "on", "interpolation": "linear", "keys": [[0, 0]]}])"),
               "can only step"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "interpolation": "cubic", "keys": [[0, 0]]}])"),
                       "tracks[0].interpolation: unknown value 'cubic'"));
  EXPECT_TRUE(contains(
      error(R"([{"parameter": "a", "keys": [[0, 0]]}, {"parameter": "a", "keys": [[0, 1]]}])"),
      "tracks[1]: parameter 'a' already has a track"));
  EXPECT_TRUE(contains(error(R"([{"camera": "roll", "keys": [[0, 0]]}])"),
                       "tracks[0].camera: unknown value 'roll'"));
  EXPECT_TRUE(
      contains(error(R"([{"camera": "fov", "parameter": "a", "keys": [[0, 0]]}])"), "not both"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, 0]], "ease": true}])"),
                       "tracks[0]: unknown key 'ease'"));
  EXPECT_TRUE(contains(error(R"([{"keys": [[0, 0]]}])"), "tracks[0]: a track has \"parameter\""));
  EXPECT_TRUE(contains(error(R"({"parameter": "a"})"), "timeline.tracks: expected a list"));
  EXPECT_TRUE(contains(
      error(R"([{"rotation": "r", "interpolation": "euler:ABC", "keys": [[0, "identity"]]}])"),
      "tracks[0].interpolation: unknown value 'euler:ABC'"));
  EXPECT_TRUE(
      contains(error(R"([{"rotation": "r", "interpolation": "nlerp", "keys": [[0, "identity"]]}])"),
               "tracks[0].interpolation: unknown value 'nlerp'"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "r", "turns": 2, "keys": [[0, "identity"]]}])"),
                       "tracks[0].turns: only an angular_velocity track"));
  EXPECT_TRUE(
      contains(error(R"([{"rotation": "r", "interpolation": "angular_velocity", "turns": 1.5,
                                  "keys": [[0, "identity"]]}])"),
               "tracks[0].turns: expected a whole number"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "r", "keys": [[0, {"rotvec": [1, 2]}]]}])"),
                       "tracks[0].keys[0][1].rotvec"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "r", "keys": [[0, "identity"]]},
                                 {"rotation": "r", "keys": [[0, "identity"]]}])"),
                       "tracks[1]: rotation track 'r' is defined twice"));
  EXPECT_TRUE(contains(
      error(
          R"([{"rotation": "r", "interpolation": "step", "ease": true, "keys": [[0, "identity"]]}])"),
      "tracks[0].ease: a step track does not move"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "", "keys": [[0, "identity"]]}])"),
                       "tracks[0].rotation: expected at least 1 character"));
}

TEST(TimelineErrors, BadKeyValuesNameTheKeyWhenEvaluated) {
  auto error = [](const std::string& tracks) {
    const SceneDescription d = with_timeline(R"({"duration": 1, "tracks": )" + tracks + "}");
    return error_of([&] { evaluate(d, ParameterSet(d.parameters), 0); });
  };
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, 0], [1, 200]]}])"),
                       "tracks[0].keys[1][1]: parameter 'a' = 200 is outside its range"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, [1, 2, 3]]]}])"),
                       "tracks[0].keys[0][1]: expected a number, not a vector"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "v", "keys": [[0, 1]]}])"), "expected a vector"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "n", "keys": [[0, 0.5]]}])"), "whole number"));
  EXPECT_TRUE(contains(error(R"([{"parameter": "a", "keys": [[0, "t"]]}])"), "keys[0][1]"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "r", "interpolation": "angular_velocity", "turns": 1,
                                  "keys": [[0, "identity"], [1, "identity"]]}])"),
                       "tracks[0].keys[1]: the same rotation as the key before"));
  EXPECT_TRUE(contains(error(R"([{"rotation": "r", "keys": [[0, {"quat": [0, 0, 0, 0]}]]}])"),
                       "tracks[0].keys[0][1]"));
}

}  // namespace
}  // namespace rotviz::scene
