#include "figure/frame_range.hpp"

#include "figure/usage_error.hpp"
#include "render/renderer.hpp"

#include <cctype>
#include <stdexcept>

namespace rotviz {
namespace {

// A non-negative decimal integer of at most 9 digits, or -1.
long parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  }
  return std::stol(s);
}

}  // namespace

Size parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  const long w = x == std::string::npos ? -1 : parse_count(text.substr(0, x));
  const long h = x == std::string::npos ? -1 : parse_count(text.substr(x + 1));
  if (w < 0 || h < 0) {
    throw UsageError("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  if (w == 0 || h == 0 || w > kMaxRenderSide || h > kMaxRenderSide || w * h > kMaxRenderPixels) {
    throw UsageError("--size " + text + ": each side must lie in 1.." +
                     std::to_string(kMaxRenderSide) + " and the area may not exceed " +
                     std::to_string(kMaxRenderPixels) +
                     " pixels (8192x8192, about 2.4 GB of frame buffers)");
  }
  return {static_cast<int>(w), static_cast<int>(h)};
}

FrameRange parse_frame_range(const std::string& text, int frames, const std::string& option) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw UsageError(option + " '" + text + "': expected A:B (half-open), A:, :B or :");
  }
  const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
  const long begin = a.empty() ? 0 : parse_count(a);
  const long end = b.empty() ? frames : parse_count(b);
  if (begin < 0 || end < 0) {
    throw UsageError(option + " '" + text + "': A and B must be whole numbers ≥ 0");
  }
  if (begin >= end || end > frames) {
    throw UsageError(option + " " + text + ": the scene has frames 0.." +
                     std::to_string(frames - 1) + ", so A:B needs 0 ≤ A < B ≤ " +
                     std::to_string(frames));
  }
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace rotviz
