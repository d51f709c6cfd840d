#pragma once
// Several frames of an animation in one PNG: the render command's --sheet (a contact sheet: a
// grid with a caption band under each frame for its number and time) and --strip (a handout
// strip: one row, nothing between the frames, e.g. euler-gimbal's approach to the singularity).
#include "image/image.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rotviz {

/// Most frames in one sheet or strip.
constexpr int kMaxSheetFrames = 256;
/// Widest and tallest sheet, in pixels (the largest image `rotviz diff` reads).
constexpr int kMaxSheetSide = 16384;

/// The frames of `option` (e.g. "--sheet"): "F1,F2,..." (whole numbers in [0, frames), repeats
/// allowed, in the order given) or a range "A:B:STEP" (A, A+STEP, ... below B; "A:B" steps by
/// 1; A and B may be left out as for --frames). 1..kMaxSheetFrames frames. Throws
/// UsageError with a one-line message naming `option`.
std::vector<int> parse_frame_list(const std::string& option, const std::string& text, int frames);

/// Where each frame goes: cells in row-major order, each a tile with a caption band under it
/// (the text layer writes the frame number there), grid lines between and around the cells.
struct SheetLayout {
  int count = 0;
  int columns = 1;
  int rows = 1;
  int tile_width = 0;
  int tile_height = 0;
  int caption_height = 0;
  int line = 0;  // grid line width
  int width = 0;
  int height = 0;

  int tile_x(int i) const { return line + (i % columns) * (tile_width + line); }
  int tile_y(int i) const { return line + (i / columns) * (tile_height + caption_height + line); }
  /// Top row of the caption band under tile `i` (caption_height rows, tile_width wide).
  int caption_y(int i) const { return tile_y(i) + tile_height; }
};

/// A handout strip: one row, no captions, no lines.
SheetLayout strip_layout(int count, int tile_width, int tile_height);
/// A contact sheet with `columns` columns (0: ceil(sqrt(count))), a caption band of a tenth of
/// the tile height (16..48 pixels), 1-pixel grid lines.
SheetLayout sheet_layout(int count, int columns, int tile_width, int tile_height);
/// Throws UsageError naming `option` if the layout is wider or taller than
/// kMaxSheetSide or larger than the renderer's pixel limit.
void check_sheet_size(const SheetLayout& layout, const std::string& option);

/// Colour of the grid lines (opaque light grey, also on a transparent sheet).
constexpr std::uint8_t kSheetLineColor[4] = {200, 200, 200, 255};

/// An empty sheet: transparent or white (as the frames' background) with the grid lines.
Image blank_sheet(const SheetLayout& layout, bool transparent);
/// Copies `tile` (tile_width × tile_height) into cell `i`.
void place_tile(Image& sheet, const SheetLayout& layout, int i, const Image& tile);
/// Copies `band` (tile_width × caption_height) into the caption band under cell `i`.
void place_caption(Image& sheet, const SheetLayout& layout, int i, const Image& band);

}  // namespace rotviz
