// Label markup: primes, sub- and superscripts (one character or a braced group), escapes, the
// forgiving cases (unclosed brace, trailing _ or ^), and UTF-8 letters kept whole.
#include "render/text_markup.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace rotviz {

bool operator==(const TextRun& a, const TextRun& b) {
  return a.text == b.text && a.script == b.script;
}
std::ostream& operator<<(std::ostream& os, const TextRun& r) {
  const char* names[] = {"normal", "sub", "super", "prime"};
  return os << "{\"" << r.text << "\", " << names[static_cast<int>(r.script)] << "}";
}

namespace {

const std::string kPrime = "\u2032";
using Runs = std::vector<TextRun>;

TEST(TextMarkup, PlainTextIsOneRun) {
  EXPECT_EQ(parse_markup("x"), (Runs{{"x", Script::normal}}));
  EXPECT_EQ(parse_markup("R(t) ±1°"), (Runs{{"R(t) ±1°", Script::normal}}));
  EXPECT_TRUE(parse_markup("").empty());
}

TEST(TextMarkup, PrimesAreRunsOfTheirOwn) {
  EXPECT_EQ(parse_markup("x'"), (Runs{{"x", Script::normal}, {kPrime, Script::prime}}));
  EXPECT_EQ(parse_markup("x''"), (Runs{{"x", Script::normal}, {kPrime + kPrime, Script::prime}}));
  EXPECT_EQ(parse_markup("x'y"),
            (Runs{{"x", Script::normal}, {kPrime, Script::prime}, {"y", Script::normal}}));
  EXPECT_EQ(parse_markup("'"), (Runs{{kPrime, Script::prime}}));
}

TEST(TextMarkup, SubscriptsAndSuperscripts) {
  EXPECT_EQ(parse_markup("x_1"), (Runs{{"x", Script::normal}, {"1", Script::sub}}));
  EXPECT_EQ(parse_markup("x_12"), (Runs{{"x", Script::normal},
                                        {"1", Script::sub},
                                        {"2", Script::normal}}));  // one character only
  EXPECT_EQ(parse_markup("x_{ab}"), (Runs{{"x", Script::normal}, {"ab", Script::sub}}));
  EXPECT_EQ(parse_markup("R^T"), (Runs{{"R", Script::normal}, {"T", Script::super}}));
  EXPECT_EQ(parse_markup("^{A}R"), (Runs{{"A", Script::super}, {"R", Script::normal}}));
  EXPECT_EQ(parse_markup("e_x^2"),
            (Runs{{"e", Script::normal}, {"x", Script::sub}, {"2", Script::super}}));
  // Adjacent runs of one script merge.
  EXPECT_EQ(parse_markup("x_a_b"), (Runs{{"x", Script::normal}, {"ab", Script::sub}}));
  // A prime inside a group is drawn at the group's size.
  EXPECT_EQ(parse_markup("x_{i'}"), (Runs{{"x", Script::normal}, {"i" + kPrime, Script::sub}}));
}

TEST(TextMarkup, Escapes) {
  EXPECT_EQ(parse_markup("a\\_b"), (Runs{{"a_b", Script::normal}}));
  EXPECT_EQ(parse_markup("\\^\\'\\\\\\{\\}"), (Runs{{"^'\\{}", Script::normal}}));
  EXPECT_EQ(parse_markup("x_\\_"), (Runs{{"x", Script::normal}, {"_", Script::sub}}));
}

TEST(TextMarkup, ForgivingCases) {
  // An unclosed group runs to the end.
  EXPECT_EQ(parse_markup("x_{ab"), (Runs{{"x", Script::normal}, {"ab", Script::sub}}));
  // A trailing _ or ^ is dropped.
  EXPECT_EQ(parse_markup("x_"), (Runs{{"x", Script::normal}}));
  EXPECT_EQ(parse_markup("x^"), (Runs{{"x", Script::normal}}));
  // A lone backslash at the end is kept as itself.
  EXPECT_EQ(parse_markup("a\\"), (Runs{{"a\\", Script::normal}}));
  // An empty group gives no run.
  EXPECT_EQ(parse_markup("x_{}y"), (Runs{{"xy", Script::normal}}));
}

TEST(TextMarkup, MultibyteLettersAreOneCharacter) {
  EXPECT_EQ(parse_markup("ω_ψ"), (Runs{{"ω", Script::normal}, {"ψ", Script::sub}}));
  EXPECT_EQ(parse_markup("x^ω2"),
            (Runs{{"x", Script::normal}, {"ω", Script::super}, {"2", Script::normal}}));
  EXPECT_EQ(parse_markup("R_{ψθ}"), (Runs{{"R", Script::normal}, {"ψθ", Script::sub}}));
  EXPECT_EQ(parse_markup("q_\U0001D4B3"),
            (Runs{{"q", Script::normal}, {"\U0001D4B3", Script::sub}}));
  EXPECT_EQ(parse_markup("ψ'"), (Runs{{"ψ", Script::normal}, {kPrime, Script::prime}}));
}

TEST(TextMarkup, PlainTextDropsTheMarkup) {
  EXPECT_EQ(plain_text(parse_markup("x_{ab}^2'")), "xab2" + kPrime);
  EXPECT_EQ(plain_text(parse_markup("\\_ω")), "_ω");
}

}  // namespace
}  // namespace rotviz
