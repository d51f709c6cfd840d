#pragma once

namespace rotviz {

/// A rectangle of pixels in GL's convention (origin at the bottom left).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

}  // namespace rotviz
