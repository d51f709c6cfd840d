// Typed scene parameters: parsing of `--set name=value` values, ranges, suggestions.
#include "scene/parameter.hpp"
#include "scene/did_you_mean.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_error_of.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotviz::scene {
namespace {



ParameterSpec spec(const std::string& name, ParameterType type, ParameterValue def = 0.0) {
  ParameterSpec s;
  s.name = name;
  s.type = type;
  s.default_value = std::move(def);
  return s;
}

double number(const ParameterSpec& s, const std::string& text, bool degrees = false) {
  return std::get<double>(parse_value(s, text, degrees));
}

TEST(Parameter, TypeNames) {
  EXPECT_STREQ(to_string(ParameterType::number), "number");
  EXPECT_STREQ(to_string(ParameterType::angle), "angle");
  EXPECT_STREQ(to_string(ParameterType::integer), "integer");
  EXPECT_STREQ(to_string(ParameterType::boolean), "boolean");
  EXPECT_STREQ(to_string(ParameterType::vec3), "vec3");
  EXPECT_STREQ(to_string(ParameterType::choice), "choice");
}

TEST(Parameter, Number) {
  const ParameterSpec s = spec("scale", ParameterType::number);
  EXPECT_DOUBLE_EQ(number(s, "1.25"), 1.25);
  EXPECT_DOUBLE_EQ(number(s, "-3"), -3.0);
  EXPECT_DOUBLE_EQ(number(s, "2*pi"), 2 * M_PI);
  EXPECT_DOUBLE_EQ(number(s, "90*deg"), M_PI / 2);
  EXPECT_DOUBLE_EQ(number(s, "90", true), 90.0);  // --degrees only affects angles
  const std::string m = error_of([&] { parse_value(s, "abc", false); });
  EXPECT_TRUE(contains(m, "parameter 'scale'")) << m;
  EXPECT_THROW(parse_value(s, "", false), SceneError);
  EXPECT_THROW(parse_value(s, "1,2,3", false), SceneError);
  EXPECT_THROW(parse_value(s, "[1, 2, 3]", false), SceneError);  // a vector is not a number
  EXPECT_THROW(parse_value(s, "1/0", false), SceneError);
}

TEST(Parameter, NumberRange) {
  ParameterSpec s = spec("radius", ParameterType::number, 1.0);
  s.min = 0.5;
  s.max = 2.0;
  EXPECT_DOUBLE_EQ(number(s, "0.5"), 0.5);  // bounds are inclusive
  EXPECT_DOUBLE_EQ(number(s, "2"), 2.0);
  const std::string m = error_of([&] { parse_value(s, "2.5", false); });
  EXPECT_TRUE(contains(m, "parameter 'radius'")) << m;
  EXPECT_TRUE(contains(m, "range [0.5, 2]")) << m;
  EXPECT_THROW(parse_value(s, "0.49", false), SceneError);
  ParameterSpec low = spec("low", ParameterType::number);
  low.max = 0.0;
  EXPECT_DOUBLE_EQ(number(low, "-1e6"), -1e6);
  EXPECT_TRUE(contains(error_of([&] { parse_value(low, "1", false); }), "-inf"))
      << "open lower end";
}

TEST(Parameter, AngleInRadiansOrDegrees) {
  ParameterSpec s = spec("angle", ParameterType::angle);
  s.min = -M_PI;
  s.max = M_PI;
  EXPECT_DOUBLE_EQ(number(s, "1.5"), 1.5);
  EXPECT_DOUBLE_EQ(number(s, "90", true), M_PI / 2);
  EXPECT_DOUBLE_EQ(number(s, "-45", true), -M_PI / 4);
  EXPECT_DOUBLE_EQ(number(s, "180", true), M_PI);  // the range is checked in radians
  EXPECT_THROW(parse_value(s, "181", true), SceneError);
  EXPECT_THROW(parse_value(s, "90", false), SceneError);  // 90 rad is outside [-π, π]
  EXPECT_DOUBLE_EQ(number(s, "pi/2"), M_PI / 2);
  // Shown in radians with degrees beside.
  const std::string shown = format_value(s, M_PI / 2);
  EXPECT_TRUE(contains(shown, "1.5708")) << shown;
  EXPECT_TRUE(contains(shown, "90")) << shown;
  EXPECT_TRUE(contains(shown, "°")) << shown;
}

TEST(Parameter, Integer) {
  ParameterSpec s = spec("frames", ParameterType::integer, 10.0);
  s.min = 1;
  s.max = 100;
  EXPECT_DOUBLE_EQ(number(s, "12"), 12.0);
  EXPECT_DOUBLE_EQ(number(s, "3*4"), 12.0);
  EXPECT_TRUE(contains(error_of([&] { parse_value(s, "2.5", false); }), "whole number"));
  EXPECT_THROW(parse_value(s, "0", false), SceneError);
  EXPECT_THROW(parse_value(s, "101", false), SceneError);
  EXPECT_THROW(parse_value(s, "many", false), SceneError);
}

TEST(Parameter, Boolean) {
  const ParameterSpec s = spec("trails", ParameterType::boolean, true);
  for (const char* yes : {"true", "1", "yes", "on"}) {
    EXPECT_EQ(std::get<bool>(parse_value(s, yes, false)), true) << yes;
  }
  for (const char* no : {"false", "0", "no", "off"}) {
    EXPECT_EQ(std::get<bool>(parse_value(s, no, false)), false) << no;
  }
  const std::string m = error_of([&] { parse_value(s, "maybe", false); });
  EXPECT_TRUE(contains(m, "parameter 'trails'")) << m;
  EXPECT_TRUE(contains(m, "true or false")) << m;
  EXPECT_THROW(parse_value(s, "", false), SceneError);
  EXPECT_THROW(parse_value(s, "2", false), SceneError);
  EXPECT_EQ(format_value(s, true), "true");
  EXPECT_EQ(format_value(s, false), "false");
}

TEST(Parameter, Vec3) {
  const ParameterSpec s = spec("axis", ParameterType::vec3, Eigen::Vector3d(0, 0, 1));
  auto vec = [&](const std::string& text) {
    return std::get<Eigen::Vector3d>(parse_value(s, text, false));
  };
  EXPECT_EIGEN_NEAR(vec("1,2,3"), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_EIGEN_NEAR(vec(" 1 , -2 , 3.5 "), Eigen::Vector3d(1, -2, 3.5), 0);
  EXPECT_EIGEN_NEAR(vec("[1, 2, 3]"), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_EIGEN_NEAR(vec("0,0,pi"), Eigen::Vector3d(0, 0, M_PI), 0);
  EXPECT_EIGEN_NEAR(vec("[1, 2, 3] * 2"), Eigen::Vector3d(2, 4, 6), 0);
  for (const char* bad : {"1,2", "1,2,3,4", "[1, 2]", "[1, 2, 3", "x,y,z", "", "5", "1,,3"}) {
    const std::string m = error_of([&] { parse_value(s, bad, false); });
    EXPECT_TRUE(contains(m, "parameter 'axis'")) << bad << ": " << m;
  }
  EXPECT_THROW(parse_value(s, "1/0,0,0", false), SceneError);
  EXPECT_EQ(format_value(s, Eigen::Vector3d(1, 0.5, -2)), "[1, 0.5, -2]");
}

TEST(Parameter, Choice) {
  ParameterSpec s = spec("projection", ParameterType::choice, std::string("perspective"));
  s.choices = {"perspective", "orthographic"};
  EXPECT_EQ(std::get<std::string>(parse_value(s, "orthographic", false)), "orthographic");
  const std::string m = error_of([&] { parse_value(s, "ortho", false); });
  EXPECT_TRUE(contains(m, "perspective, orthographic")) << m;
  EXPECT_TRUE(contains(m, "'ortho'")) << m;
  EXPECT_THROW(parse_value(s, "", false), SceneError);
  EXPECT_THROW(parse_value(s, "Perspective", false), SceneError);  // exact names
}

TEST(Parameter, CheckValueRejectsTheWrongAlternative) {
  EXPECT_THROW(check_value(spec("n", ParameterType::number), true), SceneError);
  EXPECT_THROW(check_value(spec("n", ParameterType::number), std::nan("")), SceneError);
  EXPECT_THROW(check_value(spec("n", ParameterType::number), INFINITY), SceneError);
  EXPECT_THROW(check_value(spec("b", ParameterType::boolean), 1.0), SceneError);
  EXPECT_THROW(check_value(spec("v", ParameterType::vec3), 1.0), SceneError);
  EXPECT_THROW(check_value(spec("v", ParameterType::vec3), Eigen::Vector3d(0, NAN, 0)), SceneError);
  EXPECT_THROW(check_value(spec("c", ParameterType::choice), std::string("a")), SceneError);
  EXPECT_NO_THROW(check_value(spec("n", ParameterType::number), -7.0));
  EXPECT_NO_THROW(check_value(spec("i", ParameterType::integer), 3.0));
  EXPECT_THROW(check_value(spec("i", ParameterType::integer), 3.5), SceneError);
}

std::vector<ParameterSpec> rotating_like_specs() {
  ParameterSpec axis = spec("axis", ParameterType::vec3, Eigen::Vector3d(0, 0, 1));
  ParameterSpec angle = spec("angle", ParameterType::angle, 2 * M_PI);
  angle.min = -8 * M_PI;
  angle.max = 8 * M_PI;
  ParameterSpec frames = spec("frames", ParameterType::integer, 120.0);
  frames.min = 1;
  ParameterSpec trails = spec("trails", ParameterType::boolean, true);
  ParameterSpec projection = spec("projection", ParameterType::choice, std::string("perspective"));
  projection.choices = {"perspective", "orthographic"};
  return {axis, angle, frames, trails, projection};
}

TEST(ParameterSet, DefaultsAndAssignments) {
  ParameterSet p(rotating_like_specs());
  EXPECT_EIGEN_NEAR(std::get<Eigen::Vector3d>(p.get("axis")), Eigen::Vector3d(0, 0, 1), 0);
  EXPECT_DOUBLE_EQ(p.number("angle"), 2 * M_PI);
  EXPECT_DOUBLE_EQ(p.number("frames"), 120.0);
  EXPECT_DOUBLE_EQ(p.number("trails"), 1.0);
  EXPECT_EQ(p.text("projection"), "perspective");

  p.set("axis=1,0,0", false);
  p.set("angle=90", true);
  p.set("frames=12", false);
  p.set("trails=off", false);
  p.set("projection=orthographic", false);
  EXPECT_EIGEN_NEAR(std::get<Eigen::Vector3d>(p.get("axis")), Eigen::Vector3d(1, 0, 0), 0);
  EXPECT_DOUBLE_EQ(p.number("angle"), M_PI / 2);
  EXPECT_DOUBLE_EQ(p.number("frames"), 12.0);
  EXPECT_DOUBLE_EQ(p.number("trails"), 0.0);
  EXPECT_EQ(p.text("projection"), "orthographic");
  p.set("frames=13", false);  // the last assignment wins
  EXPECT_DOUBLE_EQ(p.number("frames"), 13.0);
  EXPECT_THROW(p.set("angle", ParameterValue(Eigen::Vector3d(1, 1, 1))), SceneError);
}

TEST(ParameterSet, ProgrammaticSetIsChecked) {
  ParameterSet p(rotating_like_specs());
  p.set("angle", ParameterValue(1.0));
  EXPECT_DOUBLE_EQ(p.number("angle"), 1.0);
  EXPECT_THROW(p.set("angle", ParameterValue(100.0)), SceneError);
  EXPECT_THROW(p.set("trails", ParameterValue(1.0)), SceneError);
  EXPECT_DOUBLE_EQ(p.number("angle"), 1.0);
}

TEST(ParameterSet, ExpressionVariables) {
  ParameterSet p(rotating_like_specs());
  p.set("trails=false", false);
  ASSERT_TRUE(p.variable("angle"));
  EXPECT_DOUBLE_EQ(p.variable("angle")->scalar, 2 * M_PI);
  ASSERT_TRUE(p.variable("trails"));
  EXPECT_FALSE(p.variable("trails")->is_vector);
  EXPECT_DOUBLE_EQ(p.variable("trails")->scalar, 0.0);
  ASSERT_TRUE(p.variable("axis"));
  EXPECT_TRUE(p.variable("axis")->is_vector);
  EXPECT_FALSE(p.variable("projection"));  // choices are text, not numbers
  EXPECT_FALSE(p.variable("nosuch"));
  EXPECT_THROW(p.text("angle"), SceneError);
  EXPECT_THROW(p.number("projection"), SceneError);
}

TEST(ParameterSet, UnknownParameterSuggestsCloseNames) {
  ParameterSet p(rotating_like_specs());
  const std::string m = error_of([&] { p.set("axsi=1,0,0", false); });
  EXPECT_TRUE(contains(m, "unknown parameter 'axsi'")) << m;
  EXPECT_TRUE(contains(m, "did you mean axis")) << m;
  const std::string far = error_of([&] { p.set("zzzzzzzzzz=1", false); });
  EXPECT_TRUE(contains(far, "unknown parameter 'zzzzzzzzzz'")) << far;
  EXPECT_FALSE(contains(far, "did you mean")) << far;
  EXPECT_THROW(p.get("nosuch"), SceneError);
  EXPECT_THROW(p.number("nosuch"), SceneError);
}

TEST(ParameterSet, MalformedAssignments) {
  ParameterSet p(rotating_like_specs());
  for (const char* bad : {"angle", "", "=3", "angle 3"}) {
    const std::string m = error_of([&] { p.set(bad, false); });
    EXPECT_TRUE(contains(m, "name=value")) << bad << ": " << m;
  }
  // A bad value leaves the previous one in place.
  p.set("frames=7", false);
  EXPECT_THROW(p.set("frames=seven", false), SceneError);
  EXPECT_THROW(p.set("frames=0", false), SceneError);
  EXPECT_THROW(p.set("frames=", false), SceneError);
  EXPECT_DOUBLE_EQ(p.number("frames"), 7.0);
  // The value is everything after the first '='.
  EXPECT_THROW(p.set("frames=7=8", false), SceneError);
}

TEST(Suggestions, ClosestFirstAtMostThree) {
  const std::vector<std::string> names = {"angle", "axis", "frames", "trails", "world_frame"};
  std::vector<std::string> s = suggestions("axsi", names);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front(), "axis");
  s = suggestions("frame", names);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front(), "frames");
  s = suggestions("trial", names);
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front(), "trails");
  EXPECT_TRUE(suggestions("completely-different", names).empty());
  EXPECT_LE(suggestions("a", {"aa", "ab", "ac", "ad", "ae"}).size(), 3u);
  EXPECT_TRUE(suggestions("x", {}).empty());
}

}  // namespace
}  // namespace rotviz::scene
