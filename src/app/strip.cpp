#include "app/strip.hpp"

#include <cassert>
#include <cstring>
#include <stdexcept>

namespace rotviz {

std::vector<int> parse_frame_list(const std::string& text, int frames) {
  const std::string what = "--strip " + text + ": ";
  std::vector<int> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos ||
        item.size() > 9) {
      throw std::invalid_argument(what +
                                  "expected frame numbers separated by commas, e.g. "
                                  "0,60,120");
    }
    const int f = std::stoi(item);
    if (f >= frames) {
      throw std::invalid_argument(what + "frame " + item + " is outside 0.." +
                                  std::to_string(frames - 1));
    }
    out.push_back(f);
    if (static_cast<int>(out.size()) > kMaxStripFrames) {
      throw std::invalid_argument(what + "at most " + std::to_string(kMaxStripFrames) + " frames");
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Image tile_horizontally(const std::vector<Image>& tiles) {
  assert(!tiles.empty() && "tile_horizontally needs at least one image");
  const int w = tiles.front().width, h = tiles.front().height;
  Image out(w * static_cast<int>(tiles.size()), h);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    assert(tiles[i].width == w && tiles[i].height == h && "strip tiles must have one size");
    for (int y = 0; y < h; ++y) {
      std::memcpy(out.pixel(static_cast<int>(i) * w, y), tiles[i].pixel(0, y),
                  static_cast<std::size_t>(w) * 4);
    }
  }
  return out;
}

}  // namespace rotviz
