// The limits of scene_limits.hpp: hostile or mistaken scenes are refused with one clear error,
// before the memory or work the limit bounds (docs/hardening.md).
#include "scene/scene_limits.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error_of.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz::scene {
namespace {

std::string parse_error(const std::string& json) {
  return error_of([&] { parse_scene(json, "test.json"); });
}

std::string evaluate_error(const std::string& json) {
  const SceneDescription d = parse_scene(json, "test.json");
  return error_of([&] { evaluate(d, ParameterSet(d.parameters), 0); });
}

// `count` copies of `item`, comma-separated.
std::string repeated(const std::string& item, std::size_t count) {
  std::string out;
  out.reserve((item.size() + 1) * count);
  for (std::size_t i = 0; i < count; ++i) out += (i ? "," : "") + item;
  return out;
}

std::string scene_with(const std::string& elements) {
  return R"({"name": "s", "elements": [)" + elements + "]}";
}

TEST(SceneLimits, TwoMillionElementsAreRefusedBeforeParsing) {
  const std::string json = scene_with(repeated(R"({"type": "frame"})", 2'000'000));
  // The message names the size limit: refused by a size comparison, before a parse that would
  // build a 34 MB DOM (no clock: CI shares the machine).
  const std::string m = parse_error(json);
  EXPECT_TRUE(contains(m, "the limit is " + std::to_string(kMaxSceneFileBytes))) << m;
}

TEST(SceneLimits, ElementsWithinTheFileSizeAreCounted) {
  const std::string json = scene_with(repeated(R"({"type":"frame"})", kMaxElements + 1));
  ASSERT_LE(json.size(), kMaxSceneFileBytes);
  const std::string m = parse_error(json);
  EXPECT_TRUE(contains(m, "test.json.elements: 10001 entries; the limit is 10000")) << m;
  EXPECT_NO_THROW(parse_scene(scene_with(repeated(R"({"type":"frame"})", kMaxElements)), "t"));
}

TEST(SceneLimits, ParametersAndChoicesAreCounted) {
  std::string params;
  for (std::size_t i = 0; i <= kMaxParameters; ++i) {
    params += std::string(i ? "," : "") + R"({"name": "p)" + std::to_string(i) +
              R"(", "type": "number", "default": 0})";
  }
  std::string m = parse_error(R"({"name": "s", "parameters": [)" + params + "]}");
  EXPECT_TRUE(contains(m, "test.json.parameters: 1001 entries; the limit is 1000")) << m;
  const std::string choices = repeated(R"("c")", kMaxChoices + 1);
  m = parse_error(R"({"name": "s", "parameters": [{"name": "c", "type": "choice", "default": "c",
                    "choices": [)" +
                  choices + "]}]}");
  EXPECT_TRUE(contains(m, ".choices: 101 entries; the limit is 100")) << m;
}

// A rotation nested 100000 deep overflowed the stack of the recursive RotationSpec::parse.
TEST(SceneLimits, DeepJsonIsRefusedWhileParsing) {
  const int depth = 100'000;
  std::string json = R"({"name": "s", "elements": [{"type": "frame", "rotation": )";
  for (int i = 0; i < depth; ++i) json += R"({"compose": [)";
  json += R"("identity")";
  for (int i = 0; i < depth; ++i) json += "]}";
  json += "}]}";
  ASSERT_LE(json.size(), kMaxSceneFileBytes);
  std::string m = parse_error(json);
  EXPECT_TRUE(contains(m, "test.json: JSON nested more than 64 deep")) << m;
  m = parse_error(std::string(kMaxSceneFileBytes / 2, '[') +
                  std::string(kMaxSceneFileBytes / 2, ']'));
  EXPECT_TRUE(contains(m, "nested more than 64 deep")) << m;
  // The presets' nesting (at most 8) is far below the limit: 64 levels still parse.
  std::string ok = R"({"name": "s", "elements": [{"type": "frame", "rotation": )";
  for (int i = 0; i < 28; ++i) ok += R"({"compose": [)";
  ok += R"("identity")";
  for (int i = 0; i < 28; ++i) ok += "]}";
  ok += "}]}";
  EXPECT_NO_THROW(parse_scene(ok, "ok.json"));
}

// Found by fuzzing (fuzz/regressions/scene_json/): nlohmann's out_of_range for a number beyond
// a double escaped parse_scene and aborted rotviz.
TEST(SceneLimits, NumberBeyondADoubleIsASceneError) {
  for (const char* number : {"1e999", "-1e400", "99.9999999E9999999999999999"}) {
    const std::string m = parse_error(std::string(R"({"name": "s", "ambient": )") + number + "}");
    EXPECT_TRUE(contains(
        m, std::string("test.json: malformed JSON: number overflow parsing '") + number + "'"))
        << m;
  }
}

TEST(SceneLimits, TubePoints) {
  const std::string m = parse_error(scene_with(R"({"type": "tube", "points": [)" +
                                               repeated("[0,0,0]", kMaxTubePoints + 1) + "]}"));
  EXPECT_TRUE(contains(m, "elements[0].points: 20001 entries; the limit is 20000")) << m;
}

TEST(SceneLimits, PointsOfOneFrame) {
  // 51 orbits of 20000 samples: each within its own limit, 1.02 million points together.
  const std::string orbit =
      R"({"type": "orbit", "axis": [0, 0, 1], "point": [1, 0, 0], "to": 1, "samples": 20000,
          "ticks": 0, "arrows": 0})";
  const std::string m = evaluate_error(scene_with(repeated(orbit, 51)));
  EXPECT_TRUE(contains(m, "the tubes of one frame have more than 1000000 points")) << m;
  const SceneDescription d = parse_scene(scene_with(repeated(orbit, 49)), "t");
  EXPECT_NO_THROW(evaluate(d, ParameterSet(d.parameters), 0));
}

TEST(SceneLimits, TrailWorkIsBoundedBeforeSampling) {
  // A rotation of 1000 nodes, evaluated for each of 20000 samples: 2e7 nodes in one frame.
  std::string angle = "0";
  for (int i = 0; i < 499; ++i) angle += "+0";
  const std::string trail = R"({"type": "trail", "point": [1, 0, 0], "to": 1, "samples": 20000,
      "rotation": {"axis_angle": {"axis": [0, 0, 1], "angle": ")" +
                            angle + R"("}}})";
  // "would evaluate": refused from the sizes before sampling, not after 2e7 evaluations.
  const std::string m = evaluate_error(scene_with(trail));
  EXPECT_TRUE(contains(m,
                       "elements[0]: the trails of one frame would evaluate more than 2000000 "
                       "expression nodes"))
      << m;
}

TEST(SceneLimits, NameCannotNameAnotherPath) {
  for (const char* name : {"../../etc/x", "a/b", "/tmp/x", ".hidden", "..", "a b", "x\\\\y", ""}) {
    const std::string m = parse_error(std::string(R"({"name": ")") + name + "\"}");
    EXPECT_TRUE(contains(m, "test.json")) << name << ": " << m;
    EXPECT_TRUE(contains(m, "name")) << name << ": " << m;
  }
  EXPECT_TRUE(contains(parse_error(R"({"name": "../../etc/x"})"),
                       "test.json.name: '../../etc/x' is not allowed"));
  EXPECT_TRUE(contains(parse_error(R"({"name": ")" + std::string(kMaxNameLength + 1, 'a') + "\"}"),
                       "is not allowed"));
  for (const char* name : {"rotating-frame", "my_scene.v2", "A1"}) {
    EXPECT_EQ(parse_scene(std::string(R"({"name": ")") + name + "\"}", "t").name, name);
  }
}

TEST(SceneLimits, TitleAndDescriptionLength) {
  const std::string m =
      parse_error(R"({"name": "s", "title": ")" + std::string(kMaxTextBytes + 1, 't') + "\"}");
  EXPECT_TRUE(contains(m, "test.json.title: 65537 bytes; the limit is 65536")) << m;
  EXPECT_NO_THROW(parse_scene(
      R"({"name": "s", "description": ")" + std::string(kMaxTextBytes, 'd') + "\"}", "t"));
}

TEST(SceneLimits, LabelsOfOneFrame) {
  // kMaxLabels labels of the longest text allowed (the renderer draws this: text_render_test).
  const std::string longest = std::string(kMaxLabelBytes - 1, 'L') + "{t:.0f}";  // "0" filled in
  const std::string label = R"({"type": "label", "at": [0, 0, 0], "text": ")" + longest + "\"}";
  const SceneDescription d = parse_scene(scene_with(repeated(label, kMaxLabels)), "t");
  const Scene s = evaluate(d, ParameterSet(d.parameters), 0);
  ASSERT_EQ(s.labels.size(), kMaxLabels);
  EXPECT_EQ(s.labels[0].text.size(), kMaxLabelBytes);
  const std::string more = evaluate_error(scene_with(repeated(label, kMaxLabels + 1)));
  EXPECT_TRUE(contains(more, "elements[1000]: more than 1000 labels")) << more;
  // The length is that of the text drawn, its fields filled in.
  const std::string filled = R"({"type": "label", "at": [0, 0, 0], "text": ")" +
                             std::string(kMaxLabelBytes - 2, 'L') + "{t:.3f}\"}";
  const std::string m = evaluate_error(scene_with(R"({"type": "frame"},)" + filled));
  EXPECT_TRUE(contains(m, "elements[1]: a label of 259 bytes; the limit is 256")) << m;
}

}  // namespace
}  // namespace rotviz::scene
