// Where a scene error's JSON path points in the file (src/scene/json_location).
#include "scene/json_location.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rotviz::scene {
namespace {

// Strings holding brackets, commas, colons and escaped quotes must not end a value early.
const std::string kScene =
    "{\n"
    "  \"name\": \"a, [b] {c}: \\\"d\\\"\",\n"
    "  \"elements\": [\n"
    "    {\"type\": \"frame\", \"labels\": [\"x]\", \"y,\", \"z}\"]},\n"
    "    {\"type\": \"arrow\",\n"
    "     \"to\": [1, 2, 3], \"color\": \"prple\"}\n"
    "  ]\n"
    "}\n";

TEST(JsonLocation, FindsNestedValues) {
  EXPECT_EQ(json_location(kScene, ".name"), "line 2, column 11");
  EXPECT_EQ(json_location(kScene, ".elements"), "line 3, column 15");
  EXPECT_EQ(json_location(kScene, ".elements[0]"), "line 4, column 5");
  EXPECT_EQ(json_location(kScene, ".elements[0].labels[2]"), "line 4, column 46");
  EXPECT_EQ(json_location(kScene, ".elements[1].color"), "line 6, column 32");
  EXPECT_EQ(json_location(kScene, ".elements[1].to[1]"), "line 6, column 16");
  EXPECT_EQ(json_location(kScene, ""), "line 1, column 1");
}

TEST(JsonLocation, MissingPlacesAreEmpty) {
  EXPECT_EQ(json_location(kScene, ".nope"), "");
  EXPECT_EQ(json_location(kScene, ".elements[2]"), "");
  EXPECT_EQ(json_location(kScene, ".name.x"), "");
  EXPECT_EQ(json_location(kScene, ".elements[x]"), "");
  EXPECT_EQ(json_location(kScene, ".elements["), "");
  EXPECT_EQ(json_location(kScene, "elements"), "");
  EXPECT_EQ(json_location("", ".name"), "");
  EXPECT_EQ(json_location("[1, 2", "[5]"), "");
}

TEST(JsonLocation, AddsTheLocationAfterThePath) {
  EXPECT_EQ(with_location("s.json.elements[1].color: unknown colour 'prple'", "s.json", kScene),
            "s.json.elements[1].color (line 6, column 32): unknown colour 'prple'");
  EXPECT_EQ(
      with_location("s.json.elements[0]: unknown key 'labels' (allowed: type)", "s.json", kScene),
      "s.json.elements[0] (line 4, column 33): unknown key 'labels' (allowed: type)");
  // Not about this file, no path, or a path that is not there: unchanged.
  for (const std::string m : {"other.json.name: bad", "s.json: parameter 'a' is declared twice",
                              "s.json.nope: bad", "unknown parameter 'axs'", "s.json"}) {
    EXPECT_EQ(with_location(m, "s.json", kScene), m);
  }
}

}  // namespace
}  // namespace rotviz::scene
