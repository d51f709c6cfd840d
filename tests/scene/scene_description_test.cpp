// Scene JSON: syntax errors with line and column, strict keys, types, every element type,
// colours and rotations.
#include "scene/scene_error_of.hpp"
#include "scene/scene_description.hpp"
#include "scene/color.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>

namespace rotviz::scene {
namespace {

std::string error_of(const std::string& json, const std::string& origin = "test.json") {
  return rotviz::scene::error_of([&] { parse_scene(json, origin); });
}


// A scene with one element.
std::string with_element(const std::string& element) {
  return R"({"name": "s", "elements": [)" + element + "]}";
}

const ParameterSpec* find_parameter(const SceneDescription& d, const std::string& name) {
  for (const ParameterSpec& p : d.parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

// The line and column of a "line L, column C" message, or (0, 0).
std::pair<int, int> position(const std::string& message) {
  int line = 0, column = 0;
  const std::size_t at = message.find("line ");
  if (at != std::string::npos)
    std::sscanf(message.c_str() + at, "line %d, column %d", &line, &column);
  return {line, column};
}

Scene evaluate_frame(const SceneDescription& d, int frame = 0) {
  return evaluate(d, ParameterSet(d.parameters), frame);
}

TEST(SceneJson, MinimalScene) {
  const SceneDescription d = parse_scene(R"({"name": "minimal"})", "m.json");
  EXPECT_EQ(d.name, "minimal");
  EXPECT_TRUE(d.elements.empty());
  EXPECT_FALSE(d.lights.empty());  // default lighting
  // Every scene gets the camera parameters.
  for (const char* name : {"camera.projection", "camera.azimuth", "camera.elevation",
                           "camera.distance", "camera.fov", "camera.target"}) {
    EXPECT_NE(find_parameter(d, name), nullptr) << name;
  }
  EXPECT_EQ(frame_count(d, ParameterSet(d.parameters)), 1);
}

TEST(SceneJson, MalformedJsonReportsLineAndColumn) {
  // The ',' at line 3, column 12 is where a value was expected.
  std::string m = error_of("{\n  \"name\": \"s\",\n  \"title\": ,\n  \"x\": 1\n}", "bad.json");
  EXPECT_TRUE(contains(m, "bad.json")) << m;
  EXPECT_TRUE(contains(m, "line 3, column 12")) << m;
  // An unexpected character at the start of line 2.
  m = error_of("{\"name\": \"s\",\n@}");
  EXPECT_TRUE(contains(m, "line 2, column 1")) << m;
  // Missing comma between members: the unexpected token "title" spans line 2, columns 3-9.
  m = error_of("{\"name\": \"s\"\n  \"title\": \"t\"}");
  auto [line, column] = position(m);
  EXPECT_EQ(line, 2) << m;
  EXPECT_GE(column, 3) << m;
  EXPECT_LE(column, 9) << m;
  // A trailing comma: the '}' at line 1, column 15.
  m = error_of("{\"name\": \"s\", }");
  EXPECT_TRUE(contains(m, "line 1, column 15")) << m;
  // Truncated input: the error is at the end, after the 12 characters of line 2.
  m = error_of("{\n \"name\": \"s\"");
  EXPECT_TRUE(contains(m, "line 2, column 13")) << m;
  // Empty input and plain garbage.
  EXPECT_TRUE(contains(error_of(""), "line 1, column 1"));
  std::tie(line, column) = position(error_of("not json"));  // the literal "not" spans 1-3
  EXPECT_EQ(line, 1);
  EXPECT_GE(column, 1);
  EXPECT_LE(column, 3);
  EXPECT_TRUE(contains(error_of("{\"name\": \"s\"} extra"), "malformed JSON"));
  // One line, for the CLI.
  EXPECT_FALSE(contains(error_of("{\n\n\n  oops"), "\n"));
}

TEST(SceneJson, TopLevelMustBeAnObject) {
  EXPECT_TRUE(contains(error_of("[1, 2]"), "expected an object"));
  EXPECT_TRUE(contains(error_of("\"name\""), "expected an object"));
}

TEST(SceneJson, UnknownKeysAreErrors) {
  std::string m = error_of(R"({"name": "s", "nmae": "t"})");
  EXPECT_TRUE(contains(m, "unknown key 'nmae'")) << m;
  EXPECT_TRUE(contains(m, "test.json")) << m;
  m = error_of(with_element(R"({"type": "sphere", "colour": "x"})"));
  EXPECT_TRUE(contains(m, "elements[0]")) << m;
  EXPECT_TRUE(contains(m, "unknown key 'colour'")) << m;
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "camera": {"zoom": 2}})"), "unknown key 'zoom'"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "timeline": {"frame": 2}})"), "unknown key 'frame'"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "lights": [{"direction": [0, 0, 1], "power": 1}]})"),
               "unknown key 'power'"));
  EXPECT_TRUE(contains(
      error_of(
          R"({"name": "s", "parameters": [{"name": "a", "type": "number", "default": 1, "unit": "m"}]})"),
      "unknown key 'unit'"));
  EXPECT_TRUE(contains(
      error_of(with_element(
          R"({"type": "frame", "rotation": {"axis_angle": {"axis": [0, 0, 1], "angle": 1, "extra": 0}}})")),
      "unknown key 'extra'"));
}

TEST(SceneJson, MissingOrEmptyName) {
  EXPECT_TRUE(contains(error_of(R"({"title": "no name"})"), "missing key 'name'"));
  EXPECT_TRUE(contains(error_of(R"({"name": ""})"), "'' is not allowed"));
}

TEST(SceneJson, WrongTypes) {
  EXPECT_TRUE(contains(error_of(R"({"name": 5})"), "expected a string"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "title": ["t"]})"), "expected a string"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "parameters": {}})"), "expected a list"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "elements": 3})"), "expected a list"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "lights": {}})"), "lights"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": []})"), "expected an object"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "camera": 1})"), "expected an object"));
  std::string m = error_of(with_element(R"({"type": "sphere", "radius": true})"));
  EXPECT_TRUE(contains(m, "elements[0].radius")) << m;
  m = error_of(with_element(R"({"type": "sphere", "center": [0, 0]})"));
  EXPECT_TRUE(contains(m, "elements[0].center")) << m;
  m = error_of(with_element(R"({"type": "sphere", "center": [0, null, 0]})"));
  EXPECT_TRUE(contains(m, "elements[0].center")) << m;
  m = error_of(with_element(R"({"type": "sphere", "radius": "1 +"})"));
  EXPECT_TRUE(contains(m, "elements[0].radius")) << m;
  EXPECT_TRUE(contains(m, "column")) << m;
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": {"fps": "fast"}})"), "fast"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": {"fps": 0}})"), "fps"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "camera": {"projection": 1}})"), "expected a string"));
  // Fields evaluated when the file is read name themselves in errors.
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "camera": {"distance": [1, 2, 3]}})"), "camera.distance"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "camera": {"target": 1}})"), "camera.target"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": {"fps": "fast"}})"), "timeline.fps"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "lights": [{"direction": 1}]})"), "lights[0].direction"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "ambient": "[1, 1, 1]"})"), "ambient"));
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "frame", "style": "fancy"})")), "style"));
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": 3})")), "elements[0].type"));
}

TEST(SceneJson, WrongTypeOfTimelineLoopIsASceneError) {
  // Every wrong type must be a SceneError (one line at the CLI), not a JSON library exception.
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": {"loop": "yes"}})"), "loop"));
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "timeline": {"loop": 1}})"), "loop"));
}

TEST(SceneJson, Parameters) {
  const SceneDescription d = parse_scene(R"({"name": "s", "parameters": [
      {"name": "n", "type": "number", "default": 1.5, "description": "a number", "min": 0, "max": "2 * pi"},
      {"name": "a", "type": "angle", "default": "30 * deg", "description": "an angle"},
      {"name": "i", "type": "integer", "default": 4},
      {"name": "b", "type": "boolean", "default": false},
      {"name": "v", "type": "vec3", "default": [1, "2 * 2", 3]},
      {"name": "c", "type": "choice", "default": "ZYZ", "choices": ["ZYZ", "XYZ"]}]})",
                                         "p.json");
  const ParameterSpec* n = find_parameter(d, "n");
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->type, ParameterType::number);
  EXPECT_EQ(n->description, "a number");
  EXPECT_DOUBLE_EQ(std::get<double>(n->default_value), 1.5);
  ASSERT_TRUE(n->min && n->max);
  EXPECT_DOUBLE_EQ(*n->min, 0.0);
  EXPECT_DOUBLE_EQ(*n->max, 2 * M_PI);
  EXPECT_DOUBLE_EQ(std::get<double>(find_parameter(d, "a")->default_value), M_PI / 6);
  EXPECT_EQ(find_parameter(d, "i")->type, ParameterType::integer);
  EXPECT_EQ(std::get<bool>(find_parameter(d, "b")->default_value), false);
  EXPECT_EIGEN_NEAR(std::get<Eigen::Vector3d>(find_parameter(d, "v")->default_value),
                    Eigen::Vector3d(1, 4, 3), 0);
  const ParameterSpec* c = find_parameter(d, "c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->choices, (std::vector<std::string>{"ZYZ", "XYZ"}));
  EXPECT_EQ(std::get<std::string>(c->default_value), "ZYZ");
}

TEST(SceneJson, ParameterErrors) {
  auto param = [](const std::string& p) { return R"({"name": "s", "parameters": [)" + p + "]}"; };
  std::string m = error_of(param(R"({"name": "a", "type": "number", "default": 1},
                                   {"name": "a", "type": "number", "default": 2})"));
  EXPECT_TRUE(contains(m, "parameter 'a' is declared twice")) << m;
  m = error_of(param(R"({"name": "a", "type": "float", "default": 1})"));
  EXPECT_TRUE(contains(m, "unknown value 'float'")) << m;
  EXPECT_TRUE(
      contains(error_of(param(R"({"type": "number", "default": 1})")), "missing key 'name'"));
  EXPECT_TRUE(
      contains(error_of(param(R"({"name": "a", "type": "number"})")), "missing key 'default'"));
  EXPECT_TRUE(
      contains(error_of(param(R"({"name": "a", "type": "number", "default": 5, "max": 1})")),
               "outside its range"));
  EXPECT_TRUE(contains(error_of(param(R"({"name": "a", "type": "boolean", "default": 1})")),
                       "true or false"));
  EXPECT_TRUE(
      contains(error_of(param(R"({"name": "a", "type": "vec3", "default": 1})")), ".default"));
  EXPECT_TRUE(contains(error_of(param(R"({"name": "a", "type": "number", "default": [1, 2, 3]})")),
                       ".default"));
  EXPECT_TRUE(contains(error_of(param(R"({"name": "a", "type": "integer", "default": 1.5})")),
                       "whole number"));
  EXPECT_TRUE(contains(error_of(param(R"({"name": "a", "type": "choice", "default": "x"})")),
                       "needs \"choices\""));
  EXPECT_TRUE(contains(
      error_of(param(R"({"name": "a", "type": "choice", "default": "x", "choices": ["y"]})")),
      "one of: y"));
  EXPECT_TRUE(
      contains(error_of(param(R"({"name": "a", "type": "choice", "default": "x", "choices": []})")),
               "choices"));
  EXPECT_TRUE(contains(error_of(param(R"(3)")), "expected an object"));
  // A scene may not redeclare a standard camera parameter.
  EXPECT_TRUE(
      contains(error_of(param(R"({"name": "camera.azimuth", "type": "angle", "default": 0})")),
               "camera.azimuth"));
}

TEST(SceneJson, CameraBlockSetsTheCameraDefaults) {
  const SceneDescription d = parse_scene(
      R"({"name": "s", "camera": {"projection": "orthographic", "azimuth": "90 * deg",
          "elevation": 0.5, "distance": 7, "fov": "20 * deg", "target": [0, 0, 1]}})",
      "c.json");
  const Scene s = evaluate_frame(d);
  EXPECT_EQ(s.camera.projection, Projection::orthographic);
  EXPECT_DOUBLE_EQ(s.camera.azimuth, M_PI / 2);
  EXPECT_DOUBLE_EQ(s.camera.elevation, 0.5);
  EXPECT_DOUBLE_EQ(s.camera.distance, 7.0);
  EXPECT_DOUBLE_EQ(s.camera.fov_y, M_PI / 9);
  EXPECT_EIGEN_NEAR(s.camera.target, Eigen::Vector3d(0, 0, 1), 0);
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "camera": {"projection": "fisheye"}})"),
                       "perspective, orthographic"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "camera": {"distance": -1}})"), "camera.distance"));
}

TEST(SceneJson, Lights) {
  const SceneDescription d = parse_scene(
      R"({"name": "s", "ambient": 0.2, "lights": [{"direction": [0, 0, 1], "intensity": 0.5}]})",
      "l");
  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EIGEN_NEAR(d.lights[0].direction, Eigen::Vector3d(0, 0, 1), 0);
  EXPECT_DOUBLE_EQ(d.lights[0].intensity, 0.5);
  EXPECT_DOUBLE_EQ(d.ambient, 0.2);
  EXPECT_TRUE(contains(error_of(R"({"name": "s", "lights": [{"intensity": 1}]})"),
                       "missing key 'direction'"));
  EXPECT_TRUE(
      contains(error_of(R"({"name": "s", "lights": [{"direction": [0,0,1]}, {"direction": [0,0,1]},
      {"direction": [0,0,1]}, {"direction": [0,0,1]}, {"direction": [0,0,1]}]})"),
               "5 entries; the limit is 4"));
}

TEST(SceneElements, Frame) {
  const Scene s =
      evaluate_frame(parse_scene(with_element(R"({"type": "frame", "scale": 2, "origin": [1, 2, 3],
                       "rotation": {"axis_angle": {"axis": [0, 0, 1], "angle": "pi / 2"}}})"),
                                 "f"));
  ASSERT_EQ(s.primitives.size(), 3u);
  // Rz(90°): x → y, y → −x, z → z; arrows of length `scale` from `origin`.
  const Eigen::Vector3d expected[3] = {{0, 2, 0}, {-2, 0, 0}, {0, 0, 2}};
  for (int i = 0; i < 3; ++i) {
    const auto* a = std::get_if<Arrow>(&s.primitives[i]);
    ASSERT_NE(a, nullptr);
    EXPECT_EIGEN_NEAR(a->origin, Eigen::Vector3d(1, 2, 3), 0);
    EXPECT_EIGEN_NEAR(a->vector, expected[i], 1e-12);
    EXPECT_GT(a->radius, 0);
    EXPECT_GT(a->head_radius, a->radius);
    EXPECT_GT(a->head_length, 0);
    EXPECT_LT(a->head_length, 2.0);
  }
  // x red, y green, z blue.
  const Color x = std::get<Arrow>(s.primitives[0]).color,
              y = std::get<Arrow>(s.primitives[1]).color,
              z = std::get<Arrow>(s.primitives[2]).color;
  EXPECT_GT(x.r, std::max(x.g, x.b));
  EXPECT_GT(y.g, std::max(y.r, y.b));
  EXPECT_GT(z.b, std::max(z.r, z.g));
}

TEST(SceneElements, WorldFrameIsMutedAndThinner) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(R"({"type": "frame", "style": "world"}, {"type": "frame", "style": "body"})"),
      "f"));
  ASSERT_EQ(s.primitives.size(), 6u);
  for (int i = 0; i < 3; ++i) {
    const Arrow& world = std::get<Arrow>(s.primitives[i]);
    const Arrow& body = std::get<Arrow>(s.primitives[3 + i]);
    EXPECT_EIGEN_NEAR(world.vector, Eigen::Vector3d::Unit(i), 0);  // identity by default
    EXPECT_LT(world.radius, body.radius);
    // Muted: same hue, less saturated (max − min channel smaller).
    auto saturation = [](const Color& c) {
      return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b});
    };
    EXPECT_LT(saturation(world.color), saturation(body.color));
  }
}

TEST(SceneElements, Arrow) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(
          R"({"type": "arrow", "from": [1, 1, 0], "to": [1, 1, 2], "radius": 0.05, "color": "z"})"),
      "a"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Arrow& a = std::get<Arrow>(s.primitives[0]);
  EXPECT_EIGEN_NEAR(a.origin, Eigen::Vector3d(1, 1, 0), 0);
  EXPECT_EIGEN_NEAR(a.vector, Eigen::Vector3d(0, 0, 2), 0);  // to − from
  EXPECT_DOUBLE_EQ(a.radius, 0.05);
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "arrow", "from": [0, 0, 0]})")),
                       "missing key 'to'"));
}

TEST(SceneElements, Axis) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(
          R"({"type": "axis", "direction": [0, 3, 4], "through": [1, 0, 0], "length": 2})"),
      "a"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Arrow& a = std::get<Arrow>(s.primitives[0]);
  const Eigen::Vector3d u(0, 0.6, 0.8);
  // A line through the point along ±u, `length` each way, head at the + end.
  EXPECT_EIGEN_NEAR(a.origin, Eigen::Vector3d(1, 0, 0) - 2 * u, 1e-12);
  EXPECT_EIGEN_NEAR(a.vector, 4 * u, 1e-12);
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "axis"})")), "missing key 'direction'"));
  const SceneDescription zero =
      parse_scene(with_element(R"({"type": "axis", "direction": [0, 0, 0]})"), "z");
  try {
    evaluate_frame(zero);
    ADD_FAILURE() << "a zero axis direction must be refused";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "elements[0]")) << e.what();
  }
}

TEST(SceneElements, Sphere) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(
          R"({"type": "sphere", "center": [0, 0, "2 * 2"], "radius": 0.25, "color": "#ff000080"})"),
      "s"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Sphere& sp = std::get<Sphere>(s.primitives[0]);
  EXPECT_EIGEN_NEAR(sp.center, Eigen::Vector3d(0, 0, 4), 0);
  EXPECT_DOUBLE_EQ(sp.radius, 0.25);
  EXPECT_FLOAT_EQ(sp.color.r, 1.0f);
  EXPECT_FLOAT_EQ(sp.color.g, 0.0f);
  EXPECT_FLOAT_EQ(sp.color.a, 128 / 255.0f);
}

TEST(SceneElements, Tube) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(
          R"({"type": "tube", "points": [[0, 0, 0], [1, 0, 0], "[1, 1, 0] * 2"], "radius": 0.03})"),
      "t"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Tube& t = std::get<Tube>(s.primitives[0]);
  ASSERT_EQ(t.points.size(), 3u);
  EXPECT_EIGEN_NEAR(t.points[2], Eigen::Vector3d(2, 2, 0), 0);
  EXPECT_DOUBLE_EQ(t.radius, 0.03);
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "tube", "points": [[0, 0, 0]]})")),
                       "expected 2 to 20000 points"));
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "tube"})")), "missing key 'points'"));
  // A number where a point belongs is caught when the tube is evaluated, naming the element.
  try {
    evaluate_frame(parse_scene(with_element(R"({"type": "tube", "points": [[0, 0, 0], 7]})"), "t"));
    ADD_FAILURE() << "a number is not a point";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "elements[0]")) << e.what();
  }
}

TEST(SceneElements, TrailFollowsTheRotatedPoint) {
  // t runs 0 → 1 over 3 frames (no loop); the trail of e_x under Rz(π t) up to the current t.
  const SceneDescription d = parse_scene(
      R"({"name": "s", "timeline": {"frames": 3},
          "elements": [{"type": "trail", "point": [1, 0, 0], "samples": 5,
                        "rotation": {"axis_angle": {"axis": [0, 0, 1], "angle": "pi * t"}}}]})",
      "t");
  EXPECT_TRUE(evaluate_frame(d, 0).primitives.empty());  // nothing travelled at t = 0
  const Scene s = evaluate_frame(d, 2);                  // t = 1
  ASSERT_EQ(s.primitives.size(), 1u);
  const Tube& t = std::get<Tube>(s.primitives[0]);
  ASSERT_EQ(t.points.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const double a = M_PI * i / 4;
    EXPECT_EIGEN_NEAR(t.points[i], Eigen::Vector3d(std::cos(a), std::sin(a), 0), 1e-12) << i;
  }
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "trail", "point": [1, 0, 0]})")),
                       "missing key 'rotation'"));
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "trail", "rotation": "identity"})")),
                       "missing key 'point'"));
  const SceneDescription many = parse_scene(
      with_element(
          R"({"type": "trail", "point": [1, 0, 0], "rotation": "identity", "to": 1, "samples": "1e9"})"),
      "m");
  EXPECT_THROW(evaluate_frame(many), SceneError);
  // Written as a number, the table's range refuses it when the scene is read.
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "trail", "point": [1, 0, 0],
      "rotation": "identity", "samples": 1e9})")),
                       "samples: 1e+09 is outside [2, 20000]"));
}

TEST(SceneElements, Ring) {
  const Scene s = evaluate_frame(parse_scene(
      with_element(
          R"({"type": "ring", "center": [0, 0, 1], "normal": [1, 0, 0], "radius": 0.5, "thickness": 0.01})"),
      "r"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Ring& r = std::get<Ring>(s.primitives[0]);
  EXPECT_EIGEN_NEAR(r.center, Eigen::Vector3d(0, 0, 1), 0);
  EXPECT_EIGEN_NEAR(r.normal, Eigen::Vector3d(1, 0, 0), 0);
  EXPECT_DOUBLE_EQ(r.radius, 0.5);
  EXPECT_DOUBLE_EQ(r.thickness, 0.01);
}

TEST(SceneElements, VisibleHidesAnElement) {
  const SceneDescription d = parse_scene(R"({"name": "s", "parameters": [
      {"name": "show", "type": "boolean", "default": false}],
      "elements": [{"type": "sphere", "visible": "show"}, {"type": "sphere", "visible": 1}]})",
                                         "v");
  ParameterSet p(d.parameters);
  EXPECT_EQ(evaluate(d, p, 0).primitives.size(), 1u);
  p.set("show=true", false);
  EXPECT_EQ(evaluate(d, p, 0).primitives.size(), 2u);
}

TEST(SceneElements, UnknownType) {
  const std::string m = error_of(with_element(R"({"type": "cube"})"));
  EXPECT_TRUE(contains(m, "elements[0].type")) << m;
  EXPECT_TRUE(contains(m, "unknown element type 'cube'")) << m;
  EXPECT_TRUE(contains(error_of(with_element(R"({"radius": 1})")), "missing key 'type'"));
}

TEST(SceneElements, ErrorsNameTheElement) {
  const SceneDescription d = parse_scene(
      with_element(R"({"type": "sphere"}, {"type": "sphere", "radius": "nosuch"})"), "e.json");
  try {
    evaluate_frame(d);
    ADD_FAILURE() << "unknown name must be refused";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "elements[1]")) << e.what();
    EXPECT_TRUE(contains(e.what(), "nosuch")) << e.what();
  }
}

TEST(Color, PaletteAndHex) {
  const Color red = parse_color("#ff0000");
  EXPECT_FLOAT_EQ(red.r, 1.0f);
  EXPECT_FLOAT_EQ(red.g, 0.0f);
  EXPECT_FLOAT_EQ(red.b, 0.0f);
  EXPECT_FLOAT_EQ(red.a, 1.0f);
  const Color c = parse_color("#2040A0cc");  // upper and lower case hex digits
  EXPECT_FLOAT_EQ(c.r, 0x20 / 255.0f);
  EXPECT_FLOAT_EQ(c.g, 0x40 / 255.0f);
  EXPECT_FLOAT_EQ(c.b, 0xa0 / 255.0f);
  EXPECT_FLOAT_EQ(c.a, 0xcc / 255.0f);
  for (const char* name : {"x", "y", "z", "x-muted", "y-muted", "z-muted", "axis", "trail-x",
                           "trail-y", "trail-z", "warning", "neutral", "point"}) {
    const Color p = parse_color(name);
    EXPECT_FLOAT_EQ(p.a, 1.0f) << name;
    for (float ch : {p.r, p.g, p.b}) {
      EXPECT_GE(ch, 0.0f) << name;
      EXPECT_LE(ch, 1.0f) << name;
    }
  }
  EXPECT_GT(parse_color("x").r, parse_color("x").g);
  EXPECT_GT(parse_color("y").g, parse_color("y").r);
  EXPECT_GT(parse_color("z").b, parse_color("z").r);
}

TEST(Color, BadColours) {
  for (const char* bad : {"purple", "", "#", "#12345", "#1234567", "#gg0000", "#ff00zz80", "ff0000",
                          "X", "#ff0000 "}) {
    EXPECT_THROW(parse_color(bad), SceneError) << bad;
  }
  std::string m = error_of(with_element(R"({"type": "sphere", "color": "purple"})"));
  EXPECT_TRUE(contains(m, "elements[0].color")) << m;
  EXPECT_TRUE(contains(m, "unknown colour 'purple'")) << m;
  EXPECT_TRUE(contains(error_of(with_element(R"({"type": "sphere", "color": 16711680})")),
                       "elements[0].color"));
}

TEST(Rotations, EveryKindGivesTheSameQuarterTurn) {
  // Rz(90°) written six ways; each frame element's x arrow must point along +y.
  const char* rotations[] = {
      R"({"rotvec": [0, 0, "pi / 2"]})",
      R"({"axis_angle": {"axis": [0, 0, 5], "angle": "90 * deg"}})",
      R"j({"quat": ["sqrt(0.5)", 0, 0, "sqrt(0.5)"]})j",
      R"({"euler": {"seq": "ZYX", "angles": ["pi / 2", 0, 0]}})",
      R"({"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]})",
      R"({"compose": [{"rotvec": [0, 0, "pi / 4"]}, {"rotvec": [0, 0, "pi / 4"]}]})",
  };
  for (const char* r : rotations) {
    const Scene s = evaluate_frame(
        parse_scene(with_element(std::string(R"({"type": "frame", "rotation": )") + r + "}"), "r"));
    ASSERT_EQ(s.primitives.size(), 3u) << r;
    EXPECT_EIGEN_NEAR(std::get<Arrow>(s.primitives[0]).vector, Eigen::Vector3d(0, 1, 0), 1e-12)
        << r;
    EXPECT_EIGEN_NEAR(std::get<Arrow>(s.primitives[1]).vector, Eigen::Vector3d(-1, 0, 0), 1e-12)
        << r;
  }
}

TEST(Rotations, ComposeAppliesTheRightFactorFirst) {
  // Rz(90°) · Rx(90°): e_y → Rx → e_z → Rz → e_z; e_z → Rx → −e_y → Rz → e_x.
  const Scene s =
      evaluate_frame(parse_scene(with_element(R"({"type": "frame", "rotation": {"compose": [
      {"rotvec": [0, 0, "pi / 2"]}, {"rotvec": ["pi / 2", 0, 0]}]}})"),
                                 "c"));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EIGEN_NEAR(std::get<Arrow>(s.primitives[i]).vector, expected.col(i), 1e-12) << i;
  }
  EXPECT_EIGEN_NEAR(std::get<Arrow>(s.primitives[2]).vector, Eigen::Vector3d(1, 0, 0), 1e-12);
}

TEST(Rotations, Errors) {
  auto frame = [](const std::string& r) {
    return with_element(R"({"type": "frame", "rotation": )" + r + "}");
  };
  EXPECT_TRUE(contains(error_of(frame(R"({"spin": 1})")), "unknown rotation kind 'spin'"));
  EXPECT_TRUE(
      contains(error_of(frame(R"({"rotvec": [0, 0, 1], "quat": [1, 0, 0, 0]})")), "one key"));
  EXPECT_TRUE(contains(error_of(frame(R"("none")")), "identity"));
  EXPECT_TRUE(contains(error_of(frame(R"({"quat": [1, 0, 0]})")), "list of 4"));
  EXPECT_TRUE(contains(error_of(frame(R"({"matrix": [[1, 0, 0], [0, 1, 0]]})")), "3 rows"));
  EXPECT_TRUE(contains(error_of(frame(R"({"compose": []})")), "list of rotations"));
  EXPECT_TRUE(contains(error_of(frame(R"({"euler": {"seq": 3, "angles": [0, 0, 0]}})")), "seq"));
  EXPECT_TRUE(contains(error_of(frame(R"({"euler": {"seq": "XYZW", "angles": [0, 0, 0]}})")),
                       "elements[0].rotation.euler.seq"));
  // A matrix that is not a rotation is refused when evaluated.
  const SceneDescription d =
      parse_scene(frame(R"({"matrix": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]})"), "m");
  try {
    evaluate_frame(d);
    ADD_FAILURE() << "a scaled matrix is not a rotation";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "not a rotation")) << e.what();
  }
}

}  // namespace
}  // namespace rotviz::scene
