// Figure text as drawn: it appears only near the labels' projected anchors and in the title and
// caption bands; 4K has the layout of 720p (sizes are fractions of the height); a readout panel
// moves the figure right by half the width it reserves. One GL context for the suite.
#include "output/downsample.hpp"
#include "output/png.hpp"
#include "gl_suite.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

struct Rendered {
  scene::Scene scene;
  Image image;
};

bool same_pixel(const Image& a, const Image& b, int x, int y) {
  const std::uint8_t* p = a.pixel(x, y);
  const std::uint8_t* q = b.pixel(x, y);
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3];
}

bool white(const Image& im, int x, int y) {
  const std::uint8_t* p = im.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// Mean absolute RGB difference on the 0–255 scale, over the pixels where `mask` is set (all
// pixels when it is empty).
double mean_abs_difference(const Image& a, const Image& b, const std::vector<bool>& mask = {}) {
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!mask.empty() && !mask[static_cast<std::size_t>(y) * a.width + x]) continue;
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
      n += 3;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

class TextRender : public GlSuite<::testing::Test> {
 protected:
  static Rendered render(const std::vector<std::string>& assignments, int width, int height,
                         int frame = 36) {
    const scene::SceneDescription d = scene::load_scene("rotating-frame");
    scene::ParameterSet params(d.parameters);
    for (const std::string& a : assignments) params.set(a, false);
    Rendered r{scene::evaluate(d, params, frame), Image()};
    RenderOptions options;
    options.width = width;
    options.height = height;
    renderer().render(r.scene, options, r.image);
    return r;
  }

  // Saved for looking at (test-output/text_<name>.png).
  static void keep(const std::string& name, const Image& image) {
    const fs::path dir(ROTVIZ_TEST_OUTPUT_DIR);
    fs::create_directories(dir);
    save_png((dir / ("text_" + name + ".png")).string(), image);
  }

};


const std::vector<std::string> kNoText{"labels=false", "title=false"};

// Text on versus off: every changed pixel lies within 0.15 h of a label's projected anchor (a
// label sits at a quarter em, 0.0095 h, beyond its anchor, moved out by at most 5 quarter
// heights and ~3 characters of 0.038 h long), or in the title band (top 0.1 h: margin 0.03 h,
// font 0.033 h) or the caption band (bottom 0.1 h). Every label changes pixels near its anchor.
TEST_F(TextRender, TextIsDrawnOnlyNearAnchorsTitleAndCaption) {
  const int w = 640, h = 360;
  const Rendered with = render({}, w, h);
  const Rendered without = render(kNoText, w, h);
  keep("labels_on", with.image);
  keep("labels_off", without.image);
  ASSERT_EQ(with.scene.labels.size(), 7u);  // x y z, u, x′ y′ z′
  ASSERT_FALSE(with.scene.title.empty());
  ASSERT_FALSE(with.scene.caption.empty());

  const scene::Camera& cam = with.scene.camera;
  const Eigen::Matrix4d vp = cam.projection_matrix(double(w) / h) * cam.view();
  std::vector<Eigen::Vector2d> anchors;
  for (const scene::Label& l : with.scene.labels) {
    const Eigen::Vector4d c = vp * l.anchor.homogeneous();
    anchors.emplace_back((c.x() / c.w() * 0.5 + 0.5) * w, (0.5 - c.y() / c.w() * 0.5) * h);
  }
  const double reach = 0.15 * h;
  std::vector<int> near_anchor(anchors.size(), 0);
  int title = 0, caption = 0, stray = 0, changed = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (same_pixel(with.image, without.image, x, y)) continue;
      ++changed;
      bool explained = false;
      for (std::size_t i = 0; i < anchors.size(); ++i) {
        if ((Eigen::Vector2d(x + 0.5, y + 0.5) - anchors[i]).norm() < reach) {
          ++near_anchor[i];
          explained = true;
        }
      }
      if (y < 0.1 * h) {
        ++title;
        explained = true;
      }
      if (y >= 0.9 * h) {
        ++caption;
        explained = true;
      }
      if (!explained) {
        if (stray < 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") changed far from any text";
        ++stray;
      }
    }
  }
  EXPECT_EQ(stray, 0);
  EXPECT_GT(changed, 500);
  EXPECT_GT(title, 200);
  EXPECT_GT(caption, 200);
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    EXPECT_GT(near_anchor[i], 20) << "label '" << with.scene.labels[i].text << "' at "
                                  << anchors[i].transpose();
  }
}

// 3840×2160 box-filtered by 3 against 1280×720 (same parameters). Glyph strokes are 1–3 pixels
// wide and each font size is rounded to whole pixels at its height (title 24 px at 720p, 71 px at
// 4K: 23.7 after the filter), so a centred line's glyphs land a pixel or two apart and, compared
// pixel by pixel, correct text is as far off as no text (measured 104.5 against 95.1). Both are
// therefore box-filtered by a further 8 (cells of 0.011 h, a third of a label's height) and
// compared over the cells text changes in either image. Mean absolute RGB difference (0–255),
// measured on llvmpipe (LP_NUM_THREADS=2, 128-bit):
//   with text at both sizes                                10.1
//   geometry only (text off at both)                        0.01
//   the 720p text moved by (3, 0) px (0.4 % of the height)  10.3
//   the 720p text moved by (7, 7) px (1 % of the height)    33.0
//   control: 4K with text against 720p without text         27.2
// (with cells of 16: 4.0, 0.02, 3.2, 10.4, 15.6). So the 4K layout is the 720p one to within
// about 3 pixels of 720p; text that kept its pixel size at 4K (a third as large after the filter)
// would come close to the control. The threshold, 18, is 1.8× the measured value and two thirds
// of the control.
TEST_F(TextRender, FourKHasTheLayoutOf720p) {
  const Image text720 = render({}, 1280, 720).image;
  const Image bare720 = render(kNoText, 1280, 720).image;
  Image text4k, bare4k;
  downsample(render({}, 3840, 2160).image, 3, text4k);
  downsample(render(kNoText, 3840, 2160).image, 3, bare4k);
  keep("720p", text720);
  keep("4k_downsampled", text4k);
  ASSERT_EQ(text4k.width, 1280);
  ASSERT_EQ(text4k.height, 720);
  // The 720p text moved by (7, 7) pixels over the 720p geometry: text misplaced on purpose.
  Image moved = bare720;
  for (int y = 7; y < 720; ++y) {
    for (int x = 7; x < 1280; ++x) {
      if (!same_pixel(text720, bare720, x - 7, y - 7)) {
        std::copy_n(text720.pixel(x - 7, y - 7), 4, moved.pixel(x, y));
      }
    }
  }

  constexpr int k = 8;
  Image t720, b720, t4k, b4k, m720;
  downsample(text720, k, t720);
  downsample(bare720, k, b720);
  downsample(text4k, k, t4k);
  downsample(bare4k, k, b4k);
  downsample(moved, k, m720);
  std::vector<bool> mask(static_cast<std::size_t>(t720.width) * t720.height, false);
  std::size_t masked = 0;
  for (int y = 0; y < t720.height; ++y) {
    for (int x = 0; x < t720.width; ++x) {
      if (!same_pixel(t720, b720, x, y) || !same_pixel(t4k, b4k, x, y)) {
        mask[static_cast<std::size_t>(y) * t720.width + x] = true;
        ++masked;
      }
    }
  }
  ASSERT_GT(masked, 100u);
  const double same = mean_abs_difference(t4k, t720, mask);
  const double geometry = mean_abs_difference(b4k, b720, mask);
  const double misplaced = mean_abs_difference(m720, t720, mask);
  const double control = mean_abs_difference(t4k, b720, mask);
  std::printf(
      "%zu text cells; mean |diff|: text %.2f, geometry only %.2f, text moved 7 px %.2f, "
      "control %.2f\n",
      masked, same, geometry, misplaced, control);
  constexpr double kThreshold = 18.0;
  EXPECT_LT(same, kThreshold);
  EXPECT_LT(geometry, 1.0);
  // The measure tells misplaced or missing text.
  EXPECT_GT(misplaced, kThreshold);
  EXPECT_GT(control, kThreshold);
}

// The pixels of the readout panel: the box of the flood fill from inside its top-left corner over
// its fill colour ((0.97, 0.97, 0.98) at alpha 0.92 over white: (248, 248, 250)), grown by 2 for
// its border.
struct PixelBox {
  int x0, y0, x1, y1;  // inclusive
};
PixelBox panel_box(const Image& im, int sx, int sy) {
  auto fill = [&](int x, int y) {
    const std::uint8_t* p = im.pixel(x, y);
    return std::abs(p[0] - 248) <= 2 && std::abs(p[1] - 248) <= 2 && std::abs(p[2] - 250) <= 2;
  };
  PixelBox b{sx, sy, sx, sy};
  std::vector<bool> seen(static_cast<std::size_t>(im.width) * im.height, false);
  std::vector<std::pair<int, int>> stack{{sx, sy}};
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
    const std::size_t i = static_cast<std::size_t>(y) * im.width + x;
    if (seen[i] || !fill(x, y)) continue;
    seen[i] = true;
    b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
    stack.insert(stack.end(), {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}});
  }
  return {b.x0 - 2, b.y0 - 2, b.x1 + 2, b.y1 + 2};
}

Eigen::Vector2d centroid_of_ink(const Image& im, const PixelBox& skip) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double n = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      if (x >= skip.x0 && x <= skip.x1 && y >= skip.y0 && y <= skip.y1) continue;
      if (white(im, x, y)) continue;
      sum += Eigen::Vector2d(x, y);
      ++n;
    }
  }
  return sum / n;
}

// The renderer centres the figure in the image minus the panel: a lens shift of half the
// reserved width (the panel plus a 0.03 h margin), the same for every projected point.
TEST_F(TextRender, ReadoutMovesTheFigureRight) {
  const int w = 960, h = 540;
  const Image off = render({"labels=false", "title=false", "readout=false"}, w, h).image;
  const Image on = render({"labels=false", "title=false", "readout=true"}, w, h).image;
  keep("readout_on", on);
  const int margin = static_cast<int>(std::lround(0.03 * h));
  const PixelBox panel = panel_box(on, margin + 4, margin + 4);
  ASSERT_GT(panel.x1 - panel.x0, 0.2 * w) << "no panel found";
  ASSERT_GT(panel.y1 - panel.y0, 0.15 * h);
  const PixelBox none{-1, -1, -1, -1};
  const Eigen::Vector2d before = centroid_of_ink(off, none);
  const Eigen::Vector2d after = centroid_of_ink(on, panel);
  const double reserved = (panel.x1 - panel.x0 + 1 - 4) + 0.03 * h;  // the box less its growth
  std::printf("panel x %d..%d; centroid %.1f → %.1f (expected shift %.1f)\n", panel.x0, panel.x1,
              before.x(), after.x(), 0.5 * reserved);
  EXPECT_GT(after.x() - before.x(), 0.05 * w);
  EXPECT_NEAR(after.x() - before.x(), 0.5 * reserved, 3.0);
  EXPECT_NEAR(after.y(), before.y(), 1.0);  // moved sideways only
}

}  // namespace
}  // namespace rotviz
