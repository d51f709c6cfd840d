#include "figure/contact_sheet.hpp"
#include "figure/usage_error.hpp"

#include "figure/frame_range.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rotviz {
namespace {

bool whole_number(const std::string& s) {
  return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
}

std::vector<int> parse_range(const std::string& what, const std::string& option,
                             const std::string& text, int frames) {
  const std::size_t second = text.find(':', text.find(':') + 1);
  const std::string step_text = second == std::string::npos ? "1" : text.substr(second + 1);
  if (!whole_number(step_text) || std::stol(step_text) == 0) {
    throw UsageError(what + "STEP must be a whole number ≥ 1, as in 0:120:10");
  }
  const FrameRange range = parse_frame_range(text.substr(0, second), frames, option);
  const long step = std::stol(step_text);
  if ((range.end - range.begin + step - 1) / step > kMaxSheetFrames) {
    throw UsageError(what + "at most " + std::to_string(kMaxSheetFrames) + " frames");
  }
  std::vector<int> out;
  for (long f = range.begin; f < range.end; f += step) out.push_back(static_cast<int>(f));
  return out;
}

}  // namespace

std::vector<int> parse_frame_list(const std::string& option, const std::string& text, int frames) {
  const std::string what = option + " " + text + ": ";
  if (text.find(':') != std::string::npos) return parse_range(what, option, text, frames);
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!whole_number(item)) {
      throw UsageError(what +
                       "expected frame numbers separated by commas, e.g. 0,60,120, "
                       "or a range A:B:STEP");
    }
    const int f = std::stoi(item);
    if (f >= frames) {
      throw UsageError(what + "frame " + item + " is outside 0.." + std::to_string(frames - 1));
    }
    out.push_back(f);
    if (static_cast<int>(out.size()) > kMaxSheetFrames) {
      throw UsageError(what + "at most " + std::to_string(kMaxSheetFrames) + " frames");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

SheetLayout strip_layout(int count, int tile_width, int tile_height) {
  SheetLayout l;
  l.count = count;
  l.columns = count;
  l.rows = 1;
  l.tile_width = tile_width;
  l.tile_height = tile_height;
  l.width = count * tile_width;
  l.height = tile_height;
  return l;
}

SheetLayout sheet_layout(int count, int columns, int tile_width, int tile_height) {
  SheetLayout l;
  l.count = count;
  l.columns = columns > 0 ? std::min(columns, count)
                          : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  l.rows = (count + l.columns - 1) / l.columns;
  l.tile_width = tile_width;
  l.tile_height = tile_height;
  l.caption_height = std::clamp(tile_height / 10, 16, 48);
  l.line = 1;
  l.width = l.columns * (tile_width + l.line) + l.line;
  l.height = l.rows * (tile_height + l.caption_height + l.line) + l.line;
  return l;
}

void check_sheet_size(const SheetLayout& l, const std::string& option) {
  // No overflow: at most kMaxSheetFrames cells of at most kMaxRenderSide pixels a side.
  const long long w = l.width, h = l.height;
  if (w > kMaxSheetSide || h > kMaxSheetSide || w * h > kMaxRenderPixels) {
    throw UsageError(option + ": " + std::to_string(l.count) + " frames of " +
                     std::to_string(l.tile_width) + "x" + std::to_string(l.tile_height) +
                     " make a " + std::to_string(w) + "x" + std::to_string(h) + " image; at most " +
                     std::to_string(kMaxSheetSide) + " per side and " +
                     std::to_string(kMaxRenderPixels) + " pixels (use a smaller --size)");
  }
}

Image blank_sheet(const SheetLayout& l, bool transparent) {
  Image sheet(l.width, l.height);
  const std::uint8_t background[4] = {255, 255, 255,
                                      static_cast<std::uint8_t>(transparent ? 0 : 255)};
  for (int y = 0; y < l.height; ++y) {
    for (int x = 0; x < l.width; ++x) std::memcpy(sheet.pixel(x, y), background, 4);
  }
  if (l.line == 0) return sheet;
  for (int row = 0; row <= l.rows; ++row) {  // horizontal lines above each row and at the bottom
    const int y0 = row * (l.tile_height + l.caption_height + l.line);
    for (int y = y0; y < y0 + l.line; ++y) {
      for (int x = 0; x < l.width; ++x) std::memcpy(sheet.pixel(x, y), kSheetLineColor, 4);
    }
  }
  for (int column = 0; column <= l.columns; ++column) {
    const int x0 = column * (l.tile_width + l.line);
    for (int y = 0; y < l.height; ++y) {
      for (int x = x0; x < x0 + l.line; ++x) std::memcpy(sheet.pixel(x, y), kSheetLineColor, 4);
    }
  }
  return sheet;
}

namespace {

void copy_into(Image& sheet, int x, int y, const Image& part) {
  for (int row = 0; row < part.height; ++row) {
    std::memcpy(sheet.pixel(x, y + row), part.pixel(0, row),
                static_cast<std::size_t>(part.width) * 4);
  }
}

}  // namespace

void place_tile(Image& sheet, const SheetLayout& l, int i, const Image& tile) {
  assert(tile.width == l.tile_width && tile.height == l.tile_height && 0 <= i && i < l.count &&
         "a tile of the layout's size, in a cell of the layout");
  copy_into(sheet, l.tile_x(i), l.tile_y(i), tile);
}

void place_caption(Image& sheet, const SheetLayout& l, int i, const Image& band) {
  assert(band.width == l.tile_width && band.height == l.caption_height && 0 <= i && i < l.count &&
         "a band of the layout's size, under a cell of the layout");
  copy_into(sheet, l.tile_x(i), l.caption_y(i), band);
}

}  // namespace rotviz
