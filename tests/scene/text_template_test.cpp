// Text templates of titles, captions and labels: {expr} and {expr:.Nf} fields, choice names,
// {{ }} escapes, the errors, and format_number's shortest form without "-0".
#include "scene/text_template.hpp"
#include "scene/scene_error_of.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace rotviz::scene {
namespace {

// Variables from a table of scalars.
Variables table(const std::map<std::string, double>& values) {
  return [values](const std::string& name) -> std::optional<Value> {
    const auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return Value::of(it->second);
  };
}

ParameterSet choices() {
  return ParameterSet({{"sequence",
                        ParameterType::choice,
                        std::string("XYZ"),
                        "a choice",
                        {},
                        {},
                        {"ZYZ", "XYZ"}}});
}

std::string fill(const std::string& text, const std::map<std::string, double>& values) {
  return TextTemplate::parse(text, "t").format(table(values), choices());
}

TEST(TextTemplate, LiteralTextIsUnchanged) {
  EXPECT_EQ(fill("R(t) = exp(ω̂ t)", {}), "R(t) = exp(ω̂ t)");
  EXPECT_TRUE(TextTemplate::parse("", "t").empty());
  EXPECT_FALSE(TextTemplate::parse("a", "t").empty());
}

TEST(TextTemplate, FieldsWithAndWithoutFormat) {
  EXPECT_EQ(fill("θ = {x}°", {{"x", 2.5}}), "θ = 2.5°");
  EXPECT_EQ(fill("{x}", {{"x", 2.0}}), "2");          // trailing zeros and '.' dropped
  EXPECT_EQ(fill("{x}", {{"x", 1.23456}}), "1.235");  // at most 3 decimals
  EXPECT_EQ(fill("{x:.2f}", {{"x", 1.23456}}), "1.23");
  EXPECT_EQ(fill("{x:.0f}", {{"x", 89.6}}), "90");
  EXPECT_EQ(fill("{x:.3f}", {{"x", 2.0}}), "2.000");  // an explicit format keeps zeros
  EXPECT_EQ(fill("{x:.6f}", {{"x", 0.5}}), "0.500000");
  EXPECT_EQ(fill("{2 * x + 1:.1f}", {{"x", 1.0}}), "3.0");  // an expression
  EXPECT_EQ(fill("{x / deg:.1f}°", {{"x", 0.5 * M_PI}}), "90.0°");
  EXPECT_EQ(fill("a{x}b{y:.1f}c", {{"x", 1}, {"y", 2}}), "a1b2.0c");
}

TEST(TextTemplate, NegativeZeroIsPrintedAsZero) {
  EXPECT_EQ(fill("{x}", {{"x", -0.0001}}), "0");
  EXPECT_EQ(fill("{x:.1f}", {{"x", -0.04}}), "0.0");
  EXPECT_EQ(fill("{x:.0f}", {{"x", -0.4}}), "0");
  EXPECT_EQ(fill("{x}", {{"x", -0.0}}), "0");
  EXPECT_EQ(fill("{x:.1f}", {{"x", -0.06}}), "-0.1");  // a real negative keeps its sign
  EXPECT_EQ(fill("{x}", {{"x", -2.5}}), "-2.5");
}

TEST(TextTemplate, ChoiceParameterGivesItsText) {
  EXPECT_EQ(fill("{sequence}: θ", {}), "XYZ: θ");
  ParameterSet p = choices();
  p.set("sequence=ZYZ", false);
  EXPECT_EQ(TextTemplate::parse("seq {sequence}", "t").format(table({}), p), "seq ZYZ");
}

TEST(TextTemplate, DoubledBracesAreLiteral) {
  EXPECT_EQ(fill("{{x}}", {{"x", 1}}), "{x}");
  EXPECT_EQ(fill("{{{x}}}", {{"x", 7}}), "{7}");
  EXPECT_EQ(fill("set {{a, b}}", {}), "set {a, b}");
}

TEST(TextTemplate, ParseErrorsNameThePlaceAndTheProblem) {
  auto parse_error = [](const std::string& text) {
    return error_of([&] { TextTemplate::parse(text, "scene.caption"); });
  };
  const std::string unclosed = parse_error("t = {x");
  EXPECT_TRUE(contains(unclosed, "scene.caption")) << unclosed;
  EXPECT_TRUE(contains(unclosed, "never closed")) << unclosed;
  EXPECT_TRUE(contains(unclosed, "column 5")) << unclosed;
  // Columns count characters, not bytes: θ and ° are two bytes each in UTF-8.
  const std::string greek = parse_error("θ = 30° {x");
  EXPECT_TRUE(contains(greek, "column 9")) << greek;
  EXPECT_TRUE(contains(parse_error("φ}"), "column 2")) << parse_error("φ}");
  const std::string stray = parse_error("x}");
  EXPECT_TRUE(contains(stray, "unmatched '}'")) << stray;
  for (const char* bad : {"{x:.7f}", "{x:3f}", "{x:.2e}", "{x:}", "{x:.12f}", "{x:.f}"}) {
    const std::string e = parse_error(bad);
    EXPECT_TRUE(contains(e, "expected .Nf with N in 0..6")) << bad << ": " << e;
    EXPECT_TRUE(contains(e, "scene.caption")) << e;
  }
  for (const char* bad : {"{}", "{1 +}", "{(x}", "{:.1f}"}) {
    const std::string e = parse_error(bad);
    EXPECT_TRUE(contains(e, "scene.caption: in {")) << bad << ": " << e;
  }
}

TEST(TextTemplate, UnknownVariableIsAnErrorWhenFormatting) {
  const TextTemplate t = TextTemplate::parse("{nope}", "t");
  const std::string e = error_of([&] { t.format(table({}), choices()); });
  EXPECT_TRUE(contains(e, "nope")) << e;
}

TEST(FormatNumber, ShortestOfUpToThreeDecimals) {
  EXPECT_EQ(format_number(0.0, -1), "0");
  EXPECT_EQ(format_number(1.5, -1), "1.5");
  EXPECT_EQ(format_number(1.25, -1), "1.25");
  EXPECT_EQ(format_number(1.0004, -1), "1");
  EXPECT_EQ(format_number(10.0, -1), "10");  // zeros before the point stay
  EXPECT_EQ(format_number(100.0, 0), "100");
  EXPECT_EQ(format_number(-3.14159, -1), "-3.142");
  EXPECT_EQ(format_number(-3.14159, 2), "-3.14");
  EXPECT_EQ(format_number(-0.0004, 3), "0.000");
  EXPECT_EQ(format_number(-0.0004, -1), "0");
  EXPECT_EQ(format_number(-0.0, 2), "0.00");
  EXPECT_EQ(format_number(-0.0006, 3), "-0.001");
}

}  // namespace
}  // namespace rotviz::scene
