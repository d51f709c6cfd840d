// The render command's --sheet and --strip: parsing of the frame lists, the layouts and the
// tiling of the frames.
#include "figure/contact_sheet.hpp"
#include "figure/usage_error.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

std::vector<int> parse(const std::string& text, int frames) {
  return parse_frame_list("--sheet", text, frames);
}

TEST(ContactSheet, ParsesAFrameList) {
  EXPECT_EQ(parse("0,60,100,118,120", 121), (std::vector<int>{0, 60, 100, 118, 120}));
  EXPECT_EQ(parse("7", 8), (std::vector<int>{7}));
  EXPECT_EQ(parse("3,1,3", 4), (std::vector<int>{3, 1, 3}));  // order kept
}

TEST(ContactSheet, ParsesARangeWithAStep) {
  EXPECT_EQ(parse("0:120:30", 121), (std::vector<int>{0, 30, 60, 90}));  // half-open
  EXPECT_EQ(parse("0:121:30", 121), (std::vector<int>{0, 30, 60, 90, 120}));
  EXPECT_EQ(parse("::50", 121), (std::vector<int>{0, 50, 100}));
  EXPECT_EQ(parse("5:8", 10), (std::vector<int>{5, 6, 7}));  // step 1
  EXPECT_EQ(parse("7:", 10), (std::vector<int>{7, 8, 9}));
}

TEST(ContactSheet, RefusesBadLists) {
  for (const char* bad : {"", ",", "1,", ",1", "1,,2", "a", "1.5", "-1", " 1", "1;2", "99999999999",
                          "0:10:0", "0:10:x", "0:10:-2", "5:2:1", "0:11:1", "0:10:2:3"}) {
    EXPECT_THROW(parse(bad, 10), UsageError) << bad;
  }
  try {
    parse_frame_list("--strip", "0,10", 10);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--strip 0,10: frame 10 is outside 0..9");
  }
  std::string many = "0";
  for (int i = 1; i <= kMaxSheetFrames; ++i) many += ",0";
  EXPECT_THROW(parse(many, 1), UsageError);
  EXPECT_EQ(parse("0:" + std::to_string(kMaxSheetFrames), 1000).size(),
            static_cast<std::size_t>(kMaxSheetFrames));
  EXPECT_THROW(parse("0:" + std::to_string(kMaxSheetFrames + 1), 1000), UsageError);
}

Image tile(int i, int w, int h) {
  Image t(w, h);
  for (std::size_t k = 0; k < t.rgba.size(); ++k) {
    t.rgba[k] = static_cast<std::uint8_t>(10 * i + k % 4);
  }
  return t;
}

TEST(ContactSheet, StripTilesLeftToRight) {
  const SheetLayout l = strip_layout(3, 4, 2);
  Image s = blank_sheet(l, false);
  for (int i = 0; i < 3; ++i) place_tile(s, l, i, tile(i, 4, 2));
  ASSERT_EQ(s.width, 12);
  ASSERT_EQ(s.height, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 12; ++x) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(s.pixel(x, y)[c], 10 * (x / 4) + c) << x << "," << y;
    }
  }
}

TEST(ContactSheet, GridHasCaptionBandsAndLines) {
  // 5 tiles of 20x160 in 3 columns: 2 rows, the band a tenth of 160 = 16 pixels.
  const SheetLayout l = sheet_layout(5, 3, 20, 160);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.caption_height, 16);
  EXPECT_EQ(l.width, 1 + 3 * (20 + 1));
  EXPECT_EQ(l.height, 1 + 2 * (160 + 16 + 1));
  Image s = blank_sheet(l, true);
  for (int i = 0; i < 5; ++i) place_tile(s, l, i, tile(i + 1, 20, 160));
  // Tile 4 (second row, second column) starts after one line, one cell and a line.
  const int x4 = 1 + 21, y4 = 1 + 177;
  EXPECT_EQ(s.pixel(x4, y4)[0], 50);
  EXPECT_EQ(s.pixel(x4 + 19, y4 + 159)[3], 53);
  EXPECT_EQ(s.pixel(x4 - 1, y4)[0], kSheetLineColor[0]);  // the line left of it
  EXPECT_EQ(s.pixel(x4, y4 - 1)[3], 255);                 // the line above it
  // Its caption band: transparent background, tile width, under the tile.
  EXPECT_EQ(l.caption_y(4), y4 + 160);
  for (int y = l.caption_y(4); y < l.caption_y(4) + 16; ++y) EXPECT_EQ(s.pixel(x4 + 3, y)[3], 0);
  // The empty sixth cell stays background.
  EXPECT_EQ(s.pixel(1 + 42 + 5, y4 + 5)[3], 0);
  // Default columns: about a square.
  EXPECT_EQ(sheet_layout(12, 0, 8, 8).columns, 4);
  EXPECT_EQ(sheet_layout(16, 0, 8, 8).columns, 4);
  EXPECT_EQ(sheet_layout(3, 10, 8, 8).columns, 3);  // no more columns than frames
  // Band height limits.
  EXPECT_EQ(sheet_layout(1, 0, 8, 8).caption_height, 16);
  EXPECT_EQ(sheet_layout(1, 0, 8, 2000).caption_height, 48);
}

TEST(ContactSheet, RefusesOversizedSheets) {
  EXPECT_NO_THROW(check_sheet_size(sheet_layout(16, 4, 640, 360), "--sheet"));
  EXPECT_THROW(check_sheet_size(sheet_layout(30, 30, 640, 360), "--sheet"), UsageError);
  EXPECT_THROW(check_sheet_size(strip_layout(30, 640, 360), "--strip"), UsageError);
  try {
    check_sheet_size(sheet_layout(200, 0, 1280, 720), "--sheet");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--sheet: 200 frames of 1280x720"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rotviz
