// Image comparison (design.md, "Image-regression policy") on synthetic images whose
// differences are known: tier 1 hashes, tier 2 metrics after compositing over grey, diff strip.
#include "output/image_diff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace rotviz {
namespace {

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = a;
    }
  }
  return img;
}

TEST(ImageDiff, IdenticalImagesPassOnTheHash) {
  const Image a = filled(7, 5, 10, 20, 30, 255);
  const DiffResult r = compare(a, a, DiffTolerance{});
  EXPECT_TRUE(r.same_size);
  EXPECT_TRUE(r.identical);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.largest, 0);
  EXPECT_EQ(r.beyond, 0u);
  EXPECT_EQ(r.rms, 0.0);
}

TEST(ImageDiff, HashCoversPixelsAndSize) {
  const Image a = filled(2, 1, 1, 2, 3, 4);
  Image b = a;
  EXPECT_EQ(pixel_hash(a), pixel_hash(b));
  b.pixel(1, 0)[2] ^= 1;
  EXPECT_NE(pixel_hash(a), pixel_hash(b));
  Image c = a;  // the same bytes as a 1×2 image
  c.width = 1;
  c.height = 2;
  EXPECT_NE(pixel_hash(a), pixel_hash(c));
}

TEST(ImageDiff, KnownDifferences) {
  // 10×10 opaque grey; three pixels changed by +5 (R), +20 (G) and −2 (B).
  const Image expected = filled(10, 10, 100, 100, 100, 255);
  Image actual = expected;
  actual.pixel(0, 0)[0] = 105;
  actual.pixel(3, 4)[1] = 120;
  actual.pixel(9, 9)[2] = 98;
  DiffTolerance tol;
  tol.max_channel = 3;
  tol.max_fraction = 0.01;
  const DiffResult r = compare(actual, expected, tol);
  EXPECT_TRUE(r.same_size);
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.largest, 20);
  EXPECT_EQ(r.beyond, 2u);  // 5 and 20 exceed 3 levels; 2 does not
  EXPECT_DOUBLE_EQ(r.fraction, 0.02);
  // matplotlib's RMS: over the RGB channels of all pixels, 0–255 scale.
  EXPECT_NEAR(r.rms, std::sqrt((25.0 + 400.0 + 4.0) / (3.0 * 100.0)), 1e-12);
  EXPECT_FALSE(r.pass);  // 2% > 1%
  tol.max_fraction = 0.02;
  EXPECT_TRUE(compare(actual, expected, tol).pass);  // at most the fraction passes
  tol.max_channel = 20;
  const DiffResult loose = compare(actual, expected, tol);
  EXPECT_EQ(loose.beyond, 0u);  // beyond means strictly more than max_channel
  EXPECT_TRUE(loose.pass);
  // Symmetric.
  const DiffResult swapped = compare(expected, actual, DiffTolerance{});
  EXPECT_EQ(swapped.largest, 20);
  EXPECT_DOUBLE_EQ(swapped.rms, r.rms);
}

TEST(ImageDiff, DefaultToleranceIsTight) {
  // One pixel in 100 × 100 off by 4 levels: 1e-4 of the pixels, allowed; two are not.
  const Image expected = filled(100, 100, 50, 60, 70, 255);
  Image actual = expected;
  actual.pixel(5, 5)[0] = 54;
  EXPECT_TRUE(compare(actual, expected, DiffTolerance{}).pass);
  actual.pixel(6, 5)[0] = 54;
  EXPECT_FALSE(compare(actual, expected, DiffTolerance{}).pass);
  Image small = expected;  // three levels everywhere are within tolerance
  for (std::size_t i = 0; i < small.rgba.size(); i += 4) small.rgba[i + 1] = 63;
  const DiffResult r = compare(small, expected, DiffTolerance{});
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.largest, 3);
  EXPECT_NEAR(r.rms, std::sqrt(9.0 / 3.0), 1e-12);
}

// c·a + 128·(1 − a), a in [0, 1], rounded: straight alpha over the fixed grey.
int over_grey(int c, int a) {
  return static_cast<int>(std::lround(c * (a / 255.0) + kDiffBackground * (1 - a / 255.0)));
}

TEST(ImageDiff, CompositesOverTheGreyBackground) {
  EXPECT_EQ(kDiffBackground, 128);
  // Fully transparent pixels of any colour look the same.
  const Image a = filled(3, 3, 255, 0, 0, 0), b = filled(3, 3, 0, 255, 17, 0);
  DiffResult r = compare(a, b, DiffTolerance{});
  EXPECT_FALSE(r.identical);
  EXPECT_EQ(r.largest, 0);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_TRUE(r.pass);
  // Opaque grey 128 and transparent anything composite alike.
  r = compare(filled(2, 2, 128, 128, 128, 255), filled(2, 2, 9, 9, 9, 0), DiffTolerance{});
  EXPECT_EQ(r.largest, 0);
  // Transparent vs opaque white: 255 − 128.
  r = compare(filled(2, 2, 255, 255, 255, 255), filled(2, 2, 255, 255, 255, 0), DiffTolerance{});
  EXPECT_EQ(r.largest, 127);
  EXPECT_EQ(r.beyond, 4u);
  EXPECT_NEAR(r.rms, 127.0, 1e-12);
  // Half-transparent 200 over grey is about 164: equal to an opaque 164.
  ASSERT_EQ(over_grey(200, 128), 164);
  r = compare(filled(2, 2, 200, 200, 200, 128), filled(2, 2, 164, 164, 164, 255), DiffTolerance{});
  EXPECT_EQ(r.largest, 0);
  // A quarter-alpha red against opaque grey: the channel differences follow the formula.
  r = compare(filled(1, 1, 255, 0, 0, 64), filled(1, 1, 128, 128, 128, 255), DiffTolerance{});
  const int dr = std::abs(over_grey(255, 64) - 128), dg = std::abs(over_grey(0, 64) - 128);
  EXPECT_EQ(r.largest, std::max(dr, dg));
  EXPECT_NEAR(r.rms, std::sqrt((dr * dr + 2.0 * dg * dg) / 3.0), 1e-9);
}

TEST(ImageDiff, SizeMismatchFails) {
  const DiffResult r =
      compare(filled(4, 3, 0, 0, 0, 255), filled(3, 4, 0, 0, 0, 255), DiffTolerance{});
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.identical);
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(
      compare(filled(4, 3, 0, 0, 0, 255), filled(4, 4, 0, 0, 0, 255), DiffTolerance{}).pass);
}

TEST(ImageDiff, DiffStripLayout) {
  const int w = 4, h = 2;
  const Image expected = filled(w, h, 100, 100, 100, 255);
  Image actual = expected;
  actual.pixel(1, 0)[0] = 105;  // R + 5 → ×10 = 50
  actual.pixel(2, 1)[1] = 160;  // G + 60 → ×10 clamps at 255
  actual.pixel(3, 1)[3] = 0;    // transparent: grey on the left
  const Image strip = diff_strip(actual, expected);
  ASSERT_EQ(strip.width, 3 * w);
  ASSERT_EQ(strip.height, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < 3 * w; ++x)
      EXPECT_EQ(strip.pixel(x, y)[3], 255) << x << "," << y;  // opaque
  }
  // Left: actual; middle: expected; right: |difference| × 10.
  EXPECT_EQ(strip.pixel(1, 0)[0], 105);
  EXPECT_EQ(strip.pixel(w + 1, 0)[0], 100);
  EXPECT_EQ(strip.pixel(2 * w + 1, 0)[0], 50);
  EXPECT_EQ(strip.pixel(2 * w + 1, 0)[1], 0);
  EXPECT_EQ(strip.pixel(2 * w + 2, 1)[1], 255);
  EXPECT_EQ(strip.pixel(3, 1)[0], kDiffBackground);
  EXPECT_EQ(strip.pixel(2 * w + 3, 1)[0], std::min(255, 10 * (128 - 100)));
  EXPECT_EQ(strip.pixel(2 * w + 0, 0)[0], 0);  // unchanged pixels are black
  EXPECT_EQ(strip.pixel(w + 0, 0)[2], 100);
}

// The difference alone (the report of `rotviz test` shows it) is the strip's right third.
TEST(ImageDiff, DifferenceIsTheStripsRightThird) {
  const Image expected = filled(3, 2, 100, 100, 100, 255);
  Image actual = expected;
  actual.pixel(0, 1)[2] = 90;
  actual.pixel(2, 0)[3] = 0;
  const Image strip = diff_strip(actual, expected);
  const Image difference = difference_x10(actual, expected);
  ASSERT_EQ(difference.width, 3);
  ASSERT_EQ(difference.height, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(difference.pixel(x, y)[c], strip.pixel(6 + x, y)[c]) << x << "," << y << "," << c;
      }
    }
  }
  EXPECT_EQ(difference.pixel(0, 1)[2], 100);
}

}  // namespace
}  // namespace rotviz
