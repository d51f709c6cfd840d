// The scene expression language: grammar, precedence, values, functions and its errors.
#include "scene/scene_error_of.hpp"
#include "scene/expression.hpp"
#include "scene/scene_error.hpp"
#include "so3/eigen_matchers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace rotviz::scene {
namespace {

double eval(const std::string& text, const Variables& vars = nullptr) {
  return Expression::parse(text).scalar(vars);
}
Eigen::Vector3d eval_vec(const std::string& text, const Variables& vars = nullptr) {
  return Expression::parse(text).vector(vars);
}

std::string parse_error(const std::string& text) {
  return error_of([&] { Expression::parse(text); });
}
std::string eval_error(const std::string& text, const Variables& vars = nullptr) {
  return error_of([&] { Expression::parse(text).evaluate(vars); });
}

TEST(Expression, Numbers) {
  EXPECT_DOUBLE_EQ(eval("42"), 42.0);
  EXPECT_DOUBLE_EQ(eval("2.5"), 2.5);
  EXPECT_DOUBLE_EQ(eval(".5"), 0.5);
  EXPECT_DOUBLE_EQ(eval("1e-3"), 0.001);
  EXPECT_DOUBLE_EQ(eval("2.5E2"), 250.0);
  EXPECT_DOUBLE_EQ(eval("  7  "), 7.0);
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3"), 3.0);  // left-associative
  EXPECT_DOUBLE_EQ(eval("8 / 4 / 2"), 1.0);   // left-associative
  EXPECT_DOUBLE_EQ(eval("2 * 3 ^ 2"), 18.0);  // ^ binds tighter than *
  EXPECT_DOUBLE_EQ(eval("1 + 6 / 2 * 3"), 10.0);
  EXPECT_DOUBLE_EQ(eval("2^3^2"), 512.0);  // right-associative: 2^(3^2), not (2^3)^2 = 64
  EXPECT_DOUBLE_EQ(eval("(2^3)^2"), 64.0);
}

TEST(Expression, UnaryMinus) {
  EXPECT_DOUBLE_EQ(eval("-3"), -3.0);
  EXPECT_DOUBLE_EQ(eval("--3"), 3.0);
  EXPECT_DOUBLE_EQ(eval("2 * -3"), -6.0);
  EXPECT_DOUBLE_EQ(eval("-(1 + 2)"), -3.0);
  EXPECT_DOUBLE_EQ(eval("-2^2"), -4.0);   // -(2^2), as in mathematics
  EXPECT_DOUBLE_EQ(eval("2^-1"), 0.5);    // a signed exponent
  EXPECT_DOUBLE_EQ(eval("2^-1^2"), 0.5);  // 2^(-(1^2))
  EXPECT_DOUBLE_EQ(eval("1 - -1"), 2.0);
  EXPECT_DOUBLE_EQ(eval("+4"), 4.0);
}

TEST(Expression, Constants) {
  EXPECT_DOUBLE_EQ(eval("pi"), M_PI);
  EXPECT_DOUBLE_EQ(eval("tau"), 2 * M_PI);
  EXPECT_DOUBLE_EQ(eval("30 * deg"), M_PI / 6);
  EXPECT_DOUBLE_EQ(eval("180 * deg"), M_PI);
}

TEST(Expression, Vectors) {
  EXPECT_EIGEN_NEAR(eval_vec("[1, 2, 3]"), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_EIGEN_NEAR(eval_vec("[1, 2, 3] + [4, 5, 6]"), Eigen::Vector3d(5, 7, 9), 0);
  EXPECT_EIGEN_NEAR(eval_vec("[1, 2, 3] - [4, 5, 6]"), Eigen::Vector3d(-3, -3, -3), 0);
  EXPECT_EIGEN_NEAR(eval_vec("2 * [1, 0, -1]"), Eigen::Vector3d(2, 0, -2), 0);
  EXPECT_EIGEN_NEAR(eval_vec("[1, 0, -1] * 2"), Eigen::Vector3d(2, 0, -2), 0);
  EXPECT_EIGEN_NEAR(eval_vec("[2, 4, 6] / 2"), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_EIGEN_NEAR(eval_vec("-[1, 2, 3]"), Eigen::Vector3d(-1, -2, -3), 0);
  EXPECT_EIGEN_NEAR(eval_vec("[1 + 1, 2 * 3, -1]"), Eigen::Vector3d(2, 6, -1), 0);
  EXPECT_EIGEN_NEAR(eval_vec("vec(1, 2, 3)"), Eigen::Vector3d(1, 2, 3), 0);
}

TEST(Expression, Functions) {
  EXPECT_NEAR(eval("sin(pi / 2)"), 1.0, 1e-15);
  EXPECT_NEAR(eval("cos(pi)"), -1.0, 1e-15);
  EXPECT_NEAR(eval("tan(pi / 4)"), 1.0, 1e-15);
  EXPECT_NEAR(eval("asin(1)"), M_PI / 2, 1e-15);
  EXPECT_NEAR(eval("acos(-1)"), M_PI, 1e-15);
  EXPECT_NEAR(eval("atan(1)"), M_PI / 4, 1e-15);
  EXPECT_NEAR(eval("atan2(1, -1)"), 3 * M_PI / 4, 1e-15);  // (y, x) order
  EXPECT_DOUBLE_EQ(eval("sqrt(16)"), 4.0);
  EXPECT_DOUBLE_EQ(eval("abs(-2.5)"), 2.5);
  EXPECT_DOUBLE_EQ(eval("floor(-1.5)"), -2.0);
  EXPECT_DOUBLE_EQ(eval("min(3, -1)"), -1.0);
  EXPECT_DOUBLE_EQ(eval("max(3, -1)"), 3.0);
  EXPECT_DOUBLE_EQ(eval("clamp(5, 0, 2)"), 2.0);
  EXPECT_DOUBLE_EQ(eval("clamp(-5, 0, 2)"), 0.0);
  EXPECT_DOUBLE_EQ(eval("clamp(1.5, 0, 2)"), 1.5);
  EXPECT_DOUBLE_EQ(eval("lerp(2, 6, 0.25)"), 3.0);
  EXPECT_EIGEN_NEAR(eval_vec("lerp([0, 0, 0], [4, 8, -4], 0.5)"), Eigen::Vector3d(2, 4, -2), 0);
  EXPECT_DOUBLE_EQ(eval("smoothstep(0.5)"), 0.5);
  EXPECT_DOUBLE_EQ(eval("smoothstep(0.25)"), 3 * 0.0625 - 2 * 0.015625);  // 3s² − 2s³
  EXPECT_DOUBLE_EQ(eval("smoothstep(-1)"), 0.0);
  EXPECT_DOUBLE_EQ(eval("smoothstep(2)"), 1.0);
  EXPECT_DOUBLE_EQ(eval("norm([3, 4, 12])"), 13.0);
  EXPECT_DOUBLE_EQ(eval("dot([1, 2, 3], [4, -5, 6])"), 12.0);
  EXPECT_EIGEN_NEAR(eval_vec("cross([1, 0, 0], [0, 1, 0])"), Eigen::Vector3d(0, 0, 1), 0);
  EXPECT_EIGEN_NEAR(eval_vec("cross([0, 1, 0], [1, 0, 0])"), Eigen::Vector3d(0, 0, -1), 0);
  EXPECT_EIGEN_NEAR(eval_vec("normalize([0, 3, 4])"), Eigen::Vector3d(0, 0.6, 0.8), 1e-15);
  EXPECT_DOUBLE_EQ(eval("sin(0) + 2 * max(1, cos(0))"), 2.0);  // calls inside arithmetic
}

TEST(Expression, Variables) {
  const Variables vars = [](const std::string& name) -> std::optional<Value> {
    if (name == "a") return Value::of(2.0);
    if (name == "axis") return Value::of(Eigen::Vector3d(0, 0, 2));
    if (name == "camera.azimuth") return Value::of(0.5);
    return std::nullopt;
  };
  EXPECT_DOUBLE_EQ(eval("a * a + 1", vars), 5.0);
  EXPECT_DOUBLE_EQ(eval("camera.azimuth * 2", vars), 1.0);  // dotted names
  EXPECT_EIGEN_NEAR(eval_vec("a * normalize(axis)", vars), Eigen::Vector3d(0, 0, 2), 0);
  EXPECT_NE(eval_error("b + 1", vars).find("unknown name 'b'"), std::string::npos);
  // Without a variable lookup only the constants are known.
  EXPECT_NE(eval_error("a").find("unknown name 'a'"), std::string::npos);

  const Expression e = Expression::parse("a * sin(t) + dot(axis, [t, 0, 0])");
  const std::vector<std::string> names = e.names();
  for (const char* n : {"a", "t", "axis"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  for (const char* f : {"sin", "dot"}) {  // functions are not variables
    EXPECT_EQ(std::find(names.begin(), names.end(), f), names.end()) << f;
  }
  EXPECT_EQ(e.text(), "a * sin(t) + dot(axis, [t, 0, 0])");
}

TEST(Expression, ConstantsAreExact) {
  EXPECT_EQ(Expression::constant(0.1).scalar(nullptr), 0.1);
  EXPECT_EIGEN_NEAR(Expression::constant(Eigen::Vector3d(0.1, -2, 1e-9)).vector(nullptr),
                    Eigen::Vector3d(0.1, -2, 1e-9), 0);
}

TEST(Expression, SyntaxErrorsNameTheColumn) {
  // Columns are 1-based and point at the offending character (or one past the end).
  EXPECT_NE(parse_error("1 + ").find("column 5"), std::string::npos);
  EXPECT_NE(parse_error("2 * )").find("column 5"), std::string::npos);
  EXPECT_NE(parse_error("(1 + 2").find("column 7"), std::string::npos);
  EXPECT_NE(parse_error("1 2").find("column 3"), std::string::npos);
  EXPECT_NE(parse_error("[1, 2]").find("column 6"), std::string::npos);
  EXPECT_NE(parse_error("$x").find("column 1"), std::string::npos);
  EXPECT_NE(parse_error("sin(1,").find("column 7"), std::string::npos);
  EXPECT_NE(parse_error("").find("column 1"), std::string::npos);
  // The message quotes the expression and says what was expected.
  const std::string m = parse_error("(1 + 2");
  EXPECT_NE(m.find("'(1 + 2'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected ')'"), std::string::npos) << m;
}

TEST(Expression, TypeErrors) {
  EXPECT_NE(eval_error("[1, 2, 3] + 1").find("does not apply"), std::string::npos);
  EXPECT_NE(eval_error("[1, 2, 3] * [1, 2, 3]").find("does not apply"), std::string::npos);
  EXPECT_NE(eval_error("1 / [1, 2, 3]").find("does not apply"), std::string::npos);
  EXPECT_NE(eval_error("[1, 2, 3] ^ 2").find("does not apply"), std::string::npos);
  EXPECT_NE(eval_error("[[1, 2, 3], 0, 0]").find("must be a number"), std::string::npos);
  EXPECT_NE(eval_error("sin([1, 2, 3])").find("must be a number"), std::string::npos);
  EXPECT_NE(eval_error("norm(1)").find("must be a vector"), std::string::npos);
  EXPECT_NE(eval_error("sin(1, 2)").find("takes 1 argument"), std::string::npos);
  EXPECT_NE(eval_error("atan2(1)").find("takes 2 arguments"), std::string::npos);
  EXPECT_NE(eval_error("nosuch(1)").find("unknown function 'nosuch'"), std::string::npos);
  EXPECT_NE(eval_error("normalize([0, 0, 0])").find("zero vector"), std::string::npos);
  EXPECT_THROW(Expression::parse("[1, 2, 3]").scalar(nullptr), SceneError);
  EXPECT_THROW(Expression::parse("1").vector(nullptr), SceneError);
}

TEST(Expression, NonFiniteResultsAreErrors) {
  for (const char* text : {"1 / 0", "-1 / 0", "0 / 0", "sqrt(-1)", "asin(2)", "10 ^ 400", "1e400",
                           "[1 / 0, 0, 0]", "[0, 0, sqrt(-1)]", "0 * (1 / 0)"}) {
    EXPECT_NE(eval_error(text).find("not a finite number"), std::string::npos) << text;
  }
}

TEST(Expression, NestingDepthIsLimited) {
  auto nested = [](int depth) {
    return std::string(static_cast<std::size_t>(depth), '(') + "1" +
           std::string(static_cast<std::size_t>(depth), ')');
  };
  EXPECT_DOUBLE_EQ(eval(nested(30)), 1.0);
  EXPECT_NE(parse_error(nested(100)).find("nested"), std::string::npos);
  // Hostile input is refused, not a stack overflow.
  EXPECT_NE(parse_error(nested(100000)).find("nested"), std::string::npos);
  EXPECT_NE(parse_error(std::string(100000, '-') + "1").find("nested"), std::string::npos);
  std::string powers = "2";
  for (int i = 0; i < 2000; ++i) powers += "^1";
  EXPECT_NE(parse_error(powers).find("nested"), std::string::npos);
  std::string calls;
  for (int i = 0; i < 2000; ++i) calls += "sin(";
  EXPECT_NE(parse_error(calls + "0" + std::string(2000, ')')).find("nested"), std::string::npos);
  std::string vectors = "0";
  for (int i = 0; i < 2000; ++i) vectors = "[" + vectors + ", 0, 0]";
  EXPECT_NE(parse_error(vectors).find("nested"), std::string::npos);
  // Long flat sums are not nesting.
  std::string sum = "0";
  for (int i = 0; i < 5000; ++i) sum += " + 1";
  EXPECT_DOUBLE_EQ(eval(sum), 5000.0);
  // A scene file's worth of terms: one chain node, evaluated in a loop, not a million-deep
  // tree (which overflowed the stack when a chain was built of nested binary nodes).
  std::string huge = "0";
  huge.reserve(4'000'010);
  for (int i = 0; i < 1'000'000; ++i) huge += "+1*1";
  EXPECT_DOUBLE_EQ(eval(huge), 1e6);
}

}  // namespace
}  // namespace rotviz::scene
