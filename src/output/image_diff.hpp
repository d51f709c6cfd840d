#pragma once
// Image comparison for regression tests (design.md, "Image-regression policy"):
//   tier 1: equal hashes of the decoded RGBA pixels pass;
//   tier 2: composite both over a fixed grey, then pass if no more than `max_fraction` of the
//           pixels differ by more than `max_channel` levels in any channel.
#include "image/image.hpp"

#include <cstdint>

namespace rotviz {

struct DiffTolerance {
  int max_channel = 3;         // levels (0–255) a channel may differ by
  double max_fraction = 1e-4;  // of all pixels, allowed to exceed max_channel
};

struct DiffResult {
  bool same_size = false;
  bool identical = false;  // tier 1: equal pixel hashes
  int largest = 0;         // largest channel difference after compositing
  std::size_t beyond = 0;  // pixels with a channel difference > max_channel
  double fraction = 0.0;   // beyond / pixel count
  double rms = 0.0;        // matplotlib's RMS: RGB channels, 0–255 scale
  bool pass = false;
};

/// 64-bit FNV-1a over the size and the RGBA bytes.
std::uint64_t pixel_hash(const Image& image);

/// The colour both images are composited over (straight alpha) before tier 2.
constexpr int kDiffBackground = 128;

DiffResult compare(const Image& actual, const Image& expected, const DiffTolerance& tolerance);

/// |actual − expected| × 10 per channel after compositing both over the background, clamped
/// to 255, opaque. Precondition: same size.
Image difference_x10(const Image& actual, const Image& expected);

/// Actual | expected | |difference| × 10, side by side on the grey background (opaque).
/// Precondition: same size.
Image diff_strip(const Image& actual, const Image& expected);

}  // namespace rotviz
