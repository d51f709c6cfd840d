// The supersampling filter: k×k boxes averaged in linear light with premultiplied alpha,
// against the sRGB formulas written out here.
#include "output/downsample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace rotviz {
namespace {

// IEC 61966-2-1, written independently of the filter.
double srgb_to_linear(int level) {
  const double c = level / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
int linear_to_srgb(double l) {
  const double c = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
  return static_cast<int>(std::lround(c * 255));
}

void set(Image& im, int x, int y, int r, int g, int b, int a) {
  std::uint8_t* p = im.pixel(x, y);
  p[0] = static_cast<std::uint8_t>(r);
  p[1] = static_cast<std::uint8_t>(g);
  p[2] = static_cast<std::uint8_t>(b);
  p[3] = static_cast<std::uint8_t>(a);
}

TEST(Downsample, FactorOneCopies) {
  Image in(5, 3);
  std::mt19937 rng(7);
  for (auto& v : in.rgba) v = static_cast<std::uint8_t>(rng());
  for (int i = 3; i < 60; i += 4) in.rgba[i] = 255;  // opaque: straight colour is kept exactly
  Image out;
  downsample(in, 1, out);
  EXPECT_EQ(out.width, 5);
  EXPECT_EQ(out.height, 3);
  EXPECT_EQ(out.rgba, in.rgba);
}

TEST(Downsample, UniformBlocksKeepEveryLevel) {
  for (int k = 2; k <= kMaxSupersample; ++k) {
    Image in(256 * k, k);
    for (int x = 0; x < 256 * k; ++x) {
      for (int y = 0; y < k; ++y) set(in, x, y, x / k, 255 - x / k, (x / k * 7) % 256, 255);
    }
    Image out;
    downsample(in, k, out);
    ASSERT_EQ(out.width, 256);
    ASSERT_EQ(out.height, 1);
    for (int x = 0; x < 256; ++x) {
      const std::uint8_t* p = out.pixel(x, 0);
      EXPECT_EQ(p[0], x) << "k " << k;
      EXPECT_EQ(p[1], 255 - x);
      EXPECT_EQ(p[2], x * 7 % 256);
      EXPECT_EQ(p[3], 255);
    }
  }
}

TEST(Downsample, AveragesLightNotItsEncoding) {
  Image in(2, 2);  // a black and white checkerboard: half the light
  set(in, 0, 0, 0, 0, 0, 255);
  set(in, 1, 1, 0, 0, 0, 255);
  set(in, 1, 0, 255, 255, 255, 255);
  set(in, 0, 1, 255, 255, 255, 255);
  Image out;
  downsample(in, 2, out);
  const int half = linear_to_srgb(0.5);  // 188, not the encoded mean 128
  EXPECT_EQ(out.pixel(0, 0)[0], half);
  EXPECT_EQ(out.pixel(0, 0)[1], half);
  EXPECT_GT(half, 180);

  Image mixed(3, 3);  // one 3x3 box of arbitrary opaque levels
  double sum = 0;
  for (int i = 0; i < 9; ++i) {
    set(mixed, i % 3, i / 3, 20 * i + 10, 0, 0, 255);
    sum += srgb_to_linear(20 * i + 10);
  }
  downsample(mixed, 3, out);
  EXPECT_EQ(out.pixel(0, 0)[0], linear_to_srgb(sum / 9));
}

TEST(Downsample, TransparentColourDoesNotLeakAndAlphaIsAveraged) {
  Image in(2, 2);
  set(in, 0, 0, 255, 0, 0, 255);  // one opaque red sample
  set(in, 1, 0, 0, 255, 0, 0);    // three transparent ones whose colour is meaningless
  set(in, 0, 1, 0, 255, 0, 0);
  set(in, 1, 1, 0, 255, 0, 0);
  Image out;
  downsample(in, 2, out);
  const std::uint8_t* p = out.pixel(0, 0);
  EXPECT_EQ(p[3], 64);   // 255 / 4 rounded
  EXPECT_EQ(p[0], 255);  // straight colour: the red of the only visible sample
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 0);

  Image wide(2, 2);  // partly covered samples: weights 100 and 200
  for (int y = 0; y < 2; ++y) {
    set(wide, 0, y, 255, 0, 0, 100);
    set(wide, 1, y, 0, 0, 255, 200);
  }
  downsample(wide, 2, out);
  EXPECT_EQ(out.pixel(0, 0)[3], 150);
  EXPECT_EQ(out.pixel(0, 0)[0], linear_to_srgb(100.0 / 300.0));
  EXPECT_EQ(out.pixel(0, 0)[2], linear_to_srgb(200.0 / 300.0));

  Image clear(4, 4);  // all transparent: transparent black
  downsample(clear, 4, out);
  EXPECT_EQ(out.rgba, std::vector<std::uint8_t>(4, 0));
}

}  // namespace
}  // namespace rotviz
