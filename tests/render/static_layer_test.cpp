// The static layer (render/static_layer) and the dirty region change no pixel: every preset's
// animation rendered frame after frame with the layer (the unchanged leading opaque primitives
// copied, the rest drawn) and the dirty region (only the pixels of this and the previous frame's
// moving primitives restored and resolved) equals the same frames drawn whole, opaque and
// transparent, with and without text, into buffers that alternate as the sequence writer's do.
#include "render/static_layer.hpp"
#include "gl_suite.hpp"
#include "image/pixel_rect.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace rotviz {
namespace {

class StaticLayerPresets : public GlSuite<::testing::TestWithParam<std::string>> {};

// Sets the boolean parameter `name` when the scene has it (labels, title, readout).
void set_if_present(scene::ParameterSet& params, const std::string& name, bool value) {
  for (const scene::ParameterSpec& spec : params.specs()) {
    if (spec.name == name) params.set(name + (value ? "=true" : "=false"), false);
  }
}

TEST_P(StaticLayerPresets, AnimationEqualsDrawingEverything) {
  const scene::SceneDescription d = scene::load_scene(GetParam());
  for (bool text : {true, false}) {
    scene::ParameterSet params(d.parameters);
    set_if_present(params, "labels", text);
    set_if_present(params, "title", text);
    set_if_present(params, "readout", text);  // a panel whose numbers change every frame
    const int frames = scene::frame_count(d, params);
    // Renderers of their own: the layer and the kept frame of one are not another's.
    Renderer whole(context());
    Renderer layer_only(context());
    for (bool transparent : {false, true}) {
      RenderOptions dirty;
      dirty.width = 160;
      dirty.height = 90;
      dirty.transparent = transparent;
      RenderOptions layered = dirty;
      layered.dirty_region = false;
      RenderOptions drawn = dirty;
      drawn.static_layer = false;
      // About 12 frames spread over the animation, consecutive pairs among them (the layer is
      // built on the second frame that shares its primitives), forward then backward (trails
      // shrink: the previous frame's moving parts reach beyond this frame's).
      const int step = std::max(1, frames / 6);
      std::vector<int> order;
      for (int f = 0; f < frames; f += (f % step == 0 ? 1 : step - 1)) order.push_back(f);
      order.insert(order.end(), order.rbegin(), order.rend());
      // The dirty region's renderer first, alone on the context (so that it finds its previous
      // frame in the default framebuffer), into two buffers in turn as the sequence writer's.
      std::vector<Image> frames_dirty;
      Image a[2];
      for (std::size_t n = 0; n < order.size(); ++n) {
        Image& out = a[n % 2];
        renderer().render(scene::evaluate(d, params, order[n]), dirty, out);
        frames_dirty.push_back(out);
      }
      Image b, c;
      for (std::size_t n = 0; n < order.size(); ++n) {
        const int f = order[n];
        const scene::Scene s = scene::evaluate(d, params, f);
        whole.render(s, drawn, b);
        layer_only.render(s, layered, c);
        ASSERT_EQ(whole.static_primitives(), 0u);
        ASSERT_EQ(layer_only.moving_rect().width, 0);
        const std::string where = GetParam() + " frame " + std::to_string(f) + " (" +
                                  std::to_string(n) + " of the sequence)" +
                                  (transparent ? " transparent" : "") +
                                  (text ? " with text" : " without text");
        ASSERT_TRUE(frames_dirty[n].rgba == b.rgba) << where << ", dirty region";
        ASSERT_TRUE(c.rgba == b.rgba)
            << where << ", layer only, " << layer_only.static_primitives() << " primitives copied";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPreset, StaticLayerPresets,
                         ::testing::ValuesIn(scene::preset_names()),
                         [](const ::testing::TestParamInfo<std::string>& preset) {
                           std::string name = preset.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// rotating-frame's frames through one renderer.
class StaticLayerRotatingFrame : public ::testing::Test {
 protected:
  static RenderOptions sized(int width, int height) {
    RenderOptions options;
    options.width = width;
    options.height = height;
    return options;
  }

  Context context;
  Renderer renderer{context};
  const scene::SceneDescription d = scene::load_scene("rotating-frame");
  const scene::ParameterSet params{d.parameters};
  Image image;
};

// rotating-frame: the world frame, the axis and its sphere lead and stay; the trails and the
// body frame move. From the second frame on, exactly those are copied.
TEST_F(StaticLayerRotatingFrame, CopiesTheFixedParts) {
  RenderOptions options = sized(160, 90);
  renderer.render(scene::evaluate(d, params, 0), options, image);
  EXPECT_EQ(renderer.static_primitives(), 0u);  // nothing to compare with yet
  renderer.render(scene::evaluate(d, params, 1), options, image);
  EXPECT_EQ(renderer.static_primitives(), 5u);  // 3 world arrows, the axis, its sphere
  renderer.render(scene::evaluate(d, params, 2), options, image);
  EXPECT_EQ(renderer.static_primitives(), 5u);
  options.width = 192;  // another size: nothing held fits
  renderer.render(scene::evaluate(d, params, 3), options, image);
  EXPECT_EQ(renderer.static_primitives(), 0u);
}

// rotating-frame with the layer: the moving primitives (body frame, trails) cover a part of the
// figure, and only that part (with the previous frame's) is restored and resolved.
TEST_F(StaticLayerRotatingFrame, DirtyRegionIsTheMovingParts) {
  const RenderOptions options = sized(640, 360);
  renderer.render(scene::evaluate(d, params, 0), options, image);
  EXPECT_EQ(renderer.moving_rect().width, 0);  // no layer yet: the whole content
  for (int f = 1; f <= 2; ++f) {
    const scene::Scene s = scene::evaluate(d, params, f);
    renderer.render(s, options, image);
    const PixelRect moving = renderer.moving_rect();
    // No readout panel here, so no lens shift: the camera's own projection.
    const PixelRect content =
        content_rect(s, scene::CameraView(s.camera, options.width, options.height));
    EXPECT_GT(moving.width * moving.height, 0);
    EXPECT_LT(moving.width * moving.height, content.width * content.height / 2) << "frame " << f;
    EXPECT_GE(moving.x, content.x);
    EXPECT_GE(moving.y, content.y);
    EXPECT_LE(moving.x + moving.width, content.x + content.width);
    EXPECT_LE(moving.y + moving.height, content.y + content.height);
  }
}

// The dirty region's rectangles: every pixel of the union resolved exactly once.
TEST(PixelRectUnion, CoversEachPixelOnce) {
  const std::vector<std::vector<PixelRect>> cases = {
      {{2, 3, 10, 8}, {5, 1, 4, 4}, {0, 0, 0, 0}},    // overlapping, one empty
      {{0, 0, 6, 6}, {1, 1, 2, 2}, {8, 8, 3, 3}},     // contained, disjoint
      {{3, 3, 4, 4}, {0, 0, 12, 12}, {3, 3, 4, 4}},   // containing, repeated
      {{0, 4, 12, 2}, {4, 0, 2, 12}, {5, 5, 1, 1}}};  // a cross
  for (const auto& rects : cases) {
    const std::vector<PixelRect> pieces = disjoint_union(rects);
    for (int y = 0; y < 14; ++y) {
      for (int x = 0; x < 14; ++x) {
        auto inside = [x, y](const PixelRect& r) {
          return x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
        };
        const bool wanted = std::any_of(rects.begin(), rects.end(), inside);
        EXPECT_EQ(std::count_if(pieces.begin(), pieces.end(), inside), wanted ? 1 : 0)
            << "pixel " << x << "," << y;
      }
    }
  }
}

TEST(SamePrimitive, EveryFieldCounts) {
  scene::Arrow a;
  scene::Arrow b = a;
  EXPECT_TRUE(same_primitive(a, b));
  b.head_length += 1e-12;
  EXPECT_FALSE(same_primitive(a, b));
  b = a;
  b.color.a = 0.5f;
  EXPECT_FALSE(same_primitive(a, b));
  scene::Tube t;
  t.points = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  scene::Tube u = t;
  EXPECT_TRUE(same_primitive(t, u));
  u.points.push_back(Eigen::Vector3d::UnitY());
  EXPECT_FALSE(same_primitive(t, u));
  EXPECT_FALSE(same_primitive(scene::Primitive(scene::Sphere{}), scene::Primitive(scene::Ring{})));
}

}  // namespace
}  // namespace rotviz
