// The work budget of one frame (work_budget.hpp): a small scene whose definitions fan out
// (10^16 expression evaluations, 8^16 rotations in 1 KB) is refused with one line naming the
// element and the limit instead of running for ever; every preset stays far below the limit;
// a stop request ends an evaluation within the budget (docs/hardening.md, "Work budget").
#include "scene/work_budget.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error_of.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <string>

namespace rotviz::scene {
namespace {

// `count` copies of `item` joined by `separator`.
std::string repeated(const std::string& item, int count, const std::string& separator) {
  std::string out;
  for (int i = 0; i < count; ++i) out += (i ? separator : "") + item;
  return out;
}

// d0 = "t + 1", each dN the sum of ten copies of dN-1, up to d`levels` (10^levels uses of d0).
std::string expression_fan_out(int levels) {
  std::string define = R"("d0": "t + 1")";
  for (int n = 1; n <= levels; ++n) {
    define += ", \"d" + std::to_string(n) + "\": \"" +
              repeated("d" + std::to_string(n - 1), 10, " + ") + "\"";
  }
  return define;
}

// R0 a turn about z, each RN a compose of eight copies of RN-1, up to R`levels`.
std::string rotation_fan_out(int levels) {
  std::string define = R"("R0": {"axis_angle": {"axis": [0, 0, 1], "angle": "0.1 * t"}})";
  for (int n = 1; n <= levels; ++n) {
    define += ", \"R" + std::to_string(n) + "\": {\"compose\": [" +
              repeated("\"R" + std::to_string(n - 1) + "\"", 8, ", ") + "]}";
  }
  return define;
}

std::string scene(const std::string& define, const std::string& elements) {
  return R"({"name": "s", "define": {)" + define + R"(}, "elements": [)" + elements + "]}";
}

std::string evaluate_error(const std::string& json) {
  const SceneDescription d = parse_scene(json, "test.json");
  return error_of([&] { evaluate(d, ParameterSet(d.parameters), 0); });
}

const std::string kLimit = "work budget of " + std::to_string(kMaxFrameWork) + " units";

TEST(WorkBudget, FanOutOfDefinedExpressionsIsRefusedNamingTheElement) {
  const std::string json =
      scene(expression_fan_out(16), R"({"type": "frame"}, {"type": "sphere", "radius": "d16"})");
  EXPECT_LT(json.size(), 1200u);  // the finding's 1 KB scene
  const std::string m = evaluate_error(json);
  EXPECT_TRUE(contains(m, "test.json.elements[1]")) << m;
  EXPECT_TRUE(contains(m, kLimit)) << m;
}

TEST(WorkBudget, FanOutOfDefinedRotationsIsRefusedNamingTheElement) {
  const std::string json =
      scene(rotation_fan_out(16), R"({"type": "sphere"}, {"type": "frame", "rotation": "R16"})");
  const std::string m = evaluate_error(json);
  EXPECT_TRUE(contains(m, "test.json.elements[1]")) << m;
  EXPECT_TRUE(contains(m, kLimit)) << m;
  // The same rotation as a trail's, evaluated once a sample: its size (8^16 + ...) is counted
  // in advance, without the 8^16 steps of counting it.
  const std::string trail =
      evaluate_error(scene(rotation_fan_out(16),
                           R"({"type": "trail", "rotation": "R16", "point": [1, 0, 0], "to": 1})"));
  EXPECT_TRUE(contains(trail, "test.json.elements[0]")) << trail;
  // A quaternion path, and a readout, the same.
  EXPECT_TRUE(contains(evaluate_error(scene(rotation_fan_out(16),
                                            R"({"type": "quaternion_path", "rotation": "R16"})")),
                       "test.json.elements[0]"));
}

TEST(WorkBudget, WorkWithinTheBudgetIsDone) {
  // d5 is 10^5 uses of d0 (3 nodes) and 11111 of the sums (11 nodes): 422221 units.
  const SceneDescription d =
      parse_scene(scene(expression_fan_out(5), R"({"type": "sphere", "radius": "d5 / 1e6"})"), "t");
  WorkBudget budget;
  const Scene s = evaluate(d, ParameterSet(d.parameters), 0, budget);
  EXPECT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(budget.used(), 100'000u * 3 + 11'111u * 11);
}

TEST(WorkBudget, EveryPresetStaysFarBelowTheBudget) {
  std::size_t peak = 0;
  for (const std::string& name : preset_names()) {
    const SceneDescription d = load_scene(name);
    const ParameterSet params(d.parameters);
    const int frames = frame_count(d, params);
    std::size_t preset_peak = 0;
    for (int f = 0; f < frames; ++f) {
      WorkBudget budget;
      evaluate(d, params, f, budget);
      preset_peak = std::max(preset_peak, budget.used());
    }
    std::printf("%-28s peak %zu units a frame (%d frames)\n", name.c_str(), preset_peak, frames);
    peak = std::max(peak, preset_peak);
  }
  // docs/hardening.md states the peak: far below means a factor of 100 at least.
  EXPECT_LT(peak * 100, kMaxFrameWork) << "peak " << peak;
}

TEST(WorkBudget, AStopRequestEndsAnEvaluationWithinTheBudget) {
  const SceneDescription d =
      parse_scene(scene(expression_fan_out(5), R"({"type": "sphere", "radius": "d5 / 1e6"})"), "t");
  int asked = 0;
  const StopCheck stop = [&asked] { return ++asked >= 3 ? SIGTERM : 0; };
  try {
    evaluate(d, ParameterSet(d.parameters), 0, stop);
    ADD_FAILURE() << "the evaluation did not stop";
  } catch (const EvaluationStopped& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
  }
  EXPECT_EQ(asked, 3);  // asked during the sphere's radius, not only between elements
}

TEST(WorkBudget, SaturatingArithmetic) {
  const std::size_t most = static_cast<std::size_t>(-1);
  EXPECT_EQ(saturating_add(most - 1, 5), most);
  EXPECT_EQ(saturating_add(2, 3), 5u);
  EXPECT_EQ(saturating_multiply(most / 2, 3), most);
  EXPECT_EQ(saturating_multiply(7, 6), 42u);
  EXPECT_EQ(saturating_multiply(0, most), 0u);
}

}  // namespace
}  // namespace rotviz::scene
