// The renderer's pixels, below the goldens: the renderer is pinned as the goldens need, the
// same input gives the same pixels (no state leaks between frames, which `rotviz test -j N`
// relies on: each worker draws its own sequence of figures), and transparent renders keep
// straight alpha. The goldens themselves (every preset's still, frames and variants) are
// checked by `rotviz test tests/figures.json` (ctest: test_command.project_goldens).
#include "gl_suite.hpp"
#include "output/image_diff.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace rotviz {
namespace {

struct Figure {
  std::string preset;
  std::vector<std::string> assignments;
  int frame;
  bool transparent;
};

class RendererPixels : public GlSuite<::testing::Test> {
 protected:
  // Drawn without text, at 640x360.
  static Image render(const Figure& c) {
    const scene::SceneDescription d = scene::load_scene(c.preset);
    scene::ParameterSet params(d.parameters);
    params.set("labels=false", false);
    params.set("title=false", false);
    for (const std::string& a : c.assignments) params.set(a, false);
    RenderOptions options;
    options.width = 640;
    options.height = 360;
    options.transparent = c.transparent;
    Image image;
    renderer().render(scene::evaluate(d, params, c.frame), options, image);
    return image;
  }
};

// design.md's policy pins llvmpipe in tests; the goldens were made with the same pin.
TEST_F(RendererPixels, RendererIsPinned) {
  const char* width = std::getenv("LP_NATIVE_VECTOR_WIDTH");
  const char* threads = std::getenv("LP_NUM_THREADS");
  ASSERT_NE(width, nullptr);
  ASSERT_NE(threads, nullptr);
  EXPECT_STREQ(width, "128");
  EXPECT_STREQ(threads, "2");
  EXPECT_NE(context().renderer().find("128 bits"), std::string::npos) << context().renderer();
}

// The same input gives the same pixels: twice in a row, and after other frames were drawn
// (no state leaks between frames).
TEST_F(RendererPixels, RenderingIsDeterministic) {
  const Figure c{"rotating-frame", {}, 36, false};
  const Image first = render(c);
  const Image second = render(c);
  render(Figure{"rotating-frame", {"camera.projection=orthographic"}, 90, true});
  const Image third = render(c);
  EXPECT_EQ(pixel_hash(first), pixel_hash(second));
  EXPECT_EQ(first.rgba, third.rgba);
}

// A transparent render keeps straight alpha: background alpha 0, fully covered pixels 255,
// and an opaque pixel has the same colour as in the white-background render.
TEST_F(RendererPixels, TransparentBackgroundIsStraightAlpha) {
  const Image white = render({"rotating-frame", {}, 36, false});
  const Image clear = render({"rotating-frame", {}, 36, true});
  ASSERT_EQ(white.rgba.size(), clear.rgba.size());
  std::size_t opaque = 0, empty = 0;
  for (std::size_t i = 0; i < clear.rgba.size(); i += 4) {
    if (clear.rgba[i + 3] == 0) {
      ++empty;
      EXPECT_EQ(white.rgba[i], 255);
    } else if (clear.rgba[i + 3] == 255) {
      ++opaque;
      for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(clear.rgba[i + ch], white.rgba[i + ch]);
    }
  }
  EXPECT_GT(opaque, 1000u);
  EXPECT_GT(empty, clear.rgba.size() / 4 / 2);  // most of the frame is background
}

// A stage observer (bench/frame_stages) sees render()'s four stages in order, every frame, and
// the finishes between them change no pixel (with the figure's text: the text stage draws).
TEST_F(RendererPixels, StageObserverSeesEachStageAndChangesNoPixel) {
  const scene::SceneDescription d = scene::load_scene("rotating-frame");
  const scene::ParameterSet params(d.parameters);
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  Image plain, observed;
  renderer().render(scene::evaluate(d, params, 36), options, plain);
  std::vector<RenderStage> stages;
  renderer().set_stage_observer([&](RenderStage s) { stages.push_back(s); });
  for (int frame : {35, 36}) renderer().render(scene::evaluate(d, params, frame), options, observed);
  renderer().set_stage_observer({});
  const std::vector<RenderStage> once = {RenderStage::draw, RenderStage::resolve, RenderStage::text,
                                         RenderStage::read_back};
  std::vector<RenderStage> twice = once;
  twice.insert(twice.end(), once.begin(), once.end());
  EXPECT_EQ(stages, twice);
  EXPECT_EQ(plain.rgba, observed.rgba);
}

}  // namespace
}  // namespace rotviz
