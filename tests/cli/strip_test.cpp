// The render command's --strip: parsing of the frame list and the tiling of the frames.
#include "app/strip.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

TEST(Strip, ParsesAFrameList) {
  EXPECT_EQ(parse_frame_list("0,60,100,118,120", 121), (std::vector<int>{0, 60, 100, 118, 120}));
  EXPECT_EQ(parse_frame_list("7", 8), (std::vector<int>{7}));
  EXPECT_EQ(parse_frame_list("3,1,3", 4), (std::vector<int>{3, 1, 3}));  // order kept
}

TEST(Strip, RefusesBadLists) {
  for (const char* bad :
       {"", ",", "1,", ",1", "1,,2", "a", "1.5", "-1", " 1", "1;2", "99999999999"}) {
    EXPECT_THROW(parse_frame_list(bad, 10), std::invalid_argument) << bad;
  }
  try {
    parse_frame_list("0,10", 10);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--strip 0,10: frame 10 is outside 0..9");
  }
  std::string many = "0";
  for (int i = 1; i <= kMaxStripFrames; ++i) many += ",0";
  EXPECT_THROW(parse_frame_list(many, 1), std::invalid_argument);
}

TEST(Strip, TilesLeftToRight) {
  std::vector<Image> tiles;
  for (int i = 0; i < 3; ++i) {
    Image t(4, 2);
    for (std::size_t k = 0; k < t.rgba.size(); ++k)
      t.rgba[k] = static_cast<std::uint8_t>(10 * i + k % 4);
    tiles.push_back(t);
  }
  const Image s = tile_horizontally(tiles);
  ASSERT_EQ(s.width, 12);
  ASSERT_EQ(s.height, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 12; ++x) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(s.pixel(x, y)[c], 10 * (x / 4) + c) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace rotviz
