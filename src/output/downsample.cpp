#include "output/downsample.hpp"

#include <array>
#include <cassert>
#include <cmath>

namespace rotviz {
namespace {

// sRGB decoding of each 8-bit level (IEC 61966-2-1), to linear light in [0, 1].
std::array<float, 256> decoding_table() {
  std::array<float, 256> lin{};
  for (int i = 0; i < 256; ++i) {
    const double c = i / 255.0;
    lin[i] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return lin;
}

// Linear light in [0, 1] to the nearest sRGB level: the inverse of the table above.
std::uint8_t encode(double lin) {
  const double c = lin <= 0.0031308 ? 12.92 * lin : 1.055 * std::pow(lin, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(std::fmin(std::fmax(c, 0.0), 1.0) * 255.0));
}

}  // namespace

void downsample(const Image& in, int k, Image& out) {
  assert(k >= 1 && in.width % k == 0 && in.height % k == 0 && "downsample: k must divide the size");
  const std::array<float, 256> lin = decoding_table();
  if (out.width != in.width / k || out.height != in.height / k)
    out = Image(in.width / k, in.height / k);
  const int n = k * k;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      double sum[3] = {0, 0, 0};
      int alpha = 0;
      for (int j = 0; j < k; ++j) {
        const std::uint8_t* p = in.pixel(x * k, y * k + j);
        for (int i = 0; i < k; ++i, p += 4) {
          alpha += p[3];
          for (int c = 0; c < 3; ++c) sum[c] += p[3] * static_cast<double>(lin[p[c]]);
        }
      }
      std::uint8_t* o = out.pixel(x, y);
      o[3] = static_cast<std::uint8_t>((alpha + n / 2) / n);
      for (int c = 0; c < 3; ++c) o[c] = alpha > 0 ? encode(sum[c] / alpha) : 0;
    }
  }
}

}  // namespace rotviz
