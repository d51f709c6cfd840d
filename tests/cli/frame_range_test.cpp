// The render command's --size WxH and --frames A:B parsing.
#include "figure/frame_range.hpp"
#include "figure/usage_error.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

std::string size_error(const std::string& text) {
  try {
    parse_size(text);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for --size " << text;
  return "";
}

std::string range_error(const std::string& text, int frames) {
  try {
    parse_frame_range(text, frames);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for --frames " << text;
  return "";
}

TEST(ParseSize, WidthByHeight) {
  const Size s = parse_size("1280x720");
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(parse_size("1x1").width, 1);
  EXPECT_EQ(parse_size("007x3").width, 7);
  const Size tall = parse_size("1x" + std::to_string(kMaxRenderSide));
  EXPECT_EQ(tall.height, kMaxRenderSide);
  EXPECT_EQ(parse_size("8192x8192").width, 8192);  // exactly the area limit
}

TEST(ParseSize, Malformed) {
  for (const char* bad :
       {"", "x", "1280", "1280x", "x720", "1280X720", "1280*720", "-1x5", "+1x5", "1.5x2",
        "1280x720x3", " 1280x720", "1280x720 ", "0x1e3", "abcxdef", "1234567890x1"}) {
    const std::string m = size_error(bad);
    EXPECT_NE(m.find("--size"), std::string::npos) << bad << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(ParseSize, ZeroAndBeyondTheLimits) {
  for (const std::string& bad :
       {std::string("0x720"), std::string("1280x0"), std::string("0x0"),
        std::to_string(kMaxRenderSide + 1) + "x1", "1x" + std::to_string(kMaxRenderSide + 1),
        std::string("8193x8192"), std::string("16384x16384"), std::string("999999999x999999999")}) {
    const std::string m = size_error(bad);
    EXPECT_NE(m.find("--size"), std::string::npos) << bad << ": " << m;
  }
}

TEST(ParseFrameRange, Forms) {
  FrameRange r = parse_frame_range("3:6", 10);
  EXPECT_EQ(r.begin, 3);
  EXPECT_EQ(r.end, 6);
  r = parse_frame_range("7:", 10);
  EXPECT_EQ(r.begin, 7);
  EXPECT_EQ(r.end, 10);
  r = parse_frame_range(":4", 10);
  EXPECT_EQ(r.begin, 0);
  EXPECT_EQ(r.end, 4);
  r = parse_frame_range(":", 10);
  EXPECT_EQ(r.begin, 0);
  EXPECT_EQ(r.end, 10);
  r = parse_frame_range("9:10", 10);  // the last frame alone
  EXPECT_EQ(r.begin, 9);
  EXPECT_EQ(r.end, 10);
  r = parse_frame_range("0:1", 1);
  EXPECT_EQ(r.end, 1);
}

TEST(ParseFrameRange, MalformedOrOutOfRange) {
  for (const char* bad : {"", "3", "3-6", "a:b", "3:x", "-1:3", "1:2:3", " 1:2", "1.0:2", "6:3",
                          "5:5", "0:11", "10:", "11:12", "1234567890:1234567891"}) {
    const std::string m = range_error(bad, 10);
    EXPECT_NE(m.find("--frames"), std::string::npos) << bad << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  // The message says which frames exist.
  EXPECT_NE(range_error("0:11", 10).find("0..9"), std::string::npos);
}

}  // namespace
}  // namespace rotviz
