#include "output/image_diff.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>

namespace rotviz {
namespace {

// Channel c of pixel p composited over the background: c·a + bg·(1 − a), rounded.
int over_background(const std::uint8_t* p, int c) {
  const int a = p[3];
  return (p[c] * a + kDiffBackground * (255 - a) + 127) / 255;
}

}  // namespace

std::uint64_t pixel_hash(const Image& image) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint8_t byte) {
    h ^= byte;
    h *= 1099511628211ull;
  };
  for (int shift = 0; shift < 32; shift += 8) {
    mix(static_cast<std::uint8_t>(image.width >> shift));
    mix(static_cast<std::uint8_t>(image.height >> shift));
  }
  for (std::uint8_t b : image.rgba) mix(b);
  return h;
}

DiffResult compare(const Image& actual, const Image& expected, const DiffTolerance& tolerance) {
  DiffResult r;
  r.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!r.same_size) return r;
  r.identical = pixel_hash(actual) == pixel_hash(expected) && actual.rgba == expected.rgba;
  if (r.identical) {
    r.pass = true;
    return r;
  }
  double sum_sq = 0.0;
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* a = &actual.rgba[i * 4];
    const std::uint8_t* e = &expected.rgba[i * 4];
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(over_background(a, c) - over_background(e, c));
      sum_sq += static_cast<double>(d) * d;
      worst = std::max(worst, d);
    }
    r.largest = std::max(r.largest, worst);
    if (worst > tolerance.max_channel) ++r.beyond;
  }
  r.fraction = pixels ? static_cast<double>(r.beyond) / static_cast<double>(pixels) : 0.0;
  r.rms = pixels ? std::sqrt(sum_sq / (3.0 * static_cast<double>(pixels))) : 0.0;
  r.pass = r.fraction <= tolerance.max_fraction;
  return r;
}

Image difference_x10(const Image& actual, const Image& expected) {
  assert(actual.width == expected.width && actual.height == expected.height &&
         "difference_x10 needs images of the same size");
  Image out(actual.width, actual.height);
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      const int d =
          std::abs(over_background(&actual.rgba[i], c) - over_background(&expected.rgba[i], c));
      out.rgba[i + c] = static_cast<std::uint8_t>(std::min(255, 10 * d));
    }
    out.rgba[i + 3] = 255;
  }
  return out;
}

Image diff_strip(const Image& actual, const Image& expected) {
  assert(actual.width == expected.width && actual.height == expected.height &&
         "diff_strip needs images of the same size");
  const int w = actual.width;
  const Image difference = difference_x10(actual, expected);
  Image out(3 * w, actual.height);
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      std::uint8_t* oa = out.pixel(x, y);
      std::uint8_t* oe = out.pixel(x + w, y);
      for (int c = 0; c < 3; ++c) {
        oa[c] = static_cast<std::uint8_t>(over_background(a, c));
        oe[c] = static_cast<std::uint8_t>(over_background(e, c));
      }
      oa[3] = oe[3] = 255;
      std::copy_n(difference.pixel(x, y), 4, out.pixel(x + 2 * w, y));
    }
  }
  return out;
}

}  // namespace rotviz
