#pragma once
// An 8-bit RGBA image, straight (not premultiplied) alpha, row 0 at the top.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace rotviz {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  Image(const Image&) = default;
  Image& operator=(const Image&) = default;
  // A moved-from image is empty (0 x 0), never a size without its pixels.
  Image(Image&& o) noexcept
      : width(std::exchange(o.width, 0)),
        height(std::exchange(o.height, 0)),
        rgba(std::move(o.rgba)) {
    o.rgba.clear();
  }
  Image& operator=(Image&& o) noexcept {
    width = std::exchange(o.width, 0);
    height = std::exchange(o.height, 0);
    rgba = std::move(o.rgba);
    o.rgba.clear();
    return *this;
  }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

}  // namespace rotviz
