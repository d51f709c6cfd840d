// The static layer (render/static_layer) changes no pixel: every preset's animation rendered
// frame after frame with the layer (the unchanged leading opaque primitives copied, the rest
// drawn) equals the same frames drawn whole, sample for sample, opaque and transparent.
#include "render/static_layer.hpp"
#include "gl_suite.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace rotviz {
namespace {

class StaticLayerPresets : public GlSuite<::testing::TestWithParam<std::string>> {};

TEST_P(StaticLayerPresets, AnimationEqualsDrawingEverything) {
  const scene::SceneDescription d = scene::load_scene(GetParam());
  const scene::ParameterSet params(d.parameters);
  const int frames = scene::frame_count(d, params);
  Renderer whole(context());  // its own renderer: the layer of one is not the other's
  for (bool transparent : {false, true}) {
    RenderOptions cached;
    cached.width = 160;
    cached.height = 90;
    cached.transparent = transparent;
    RenderOptions drawn = cached;
    drawn.static_layer = false;
    // About 24 frames spread over the animation, consecutive pairs among them (the layer is
    // built on the second frame that shares its primitives).
    const int step = std::max(1, frames / 12);
    Image a, b;
    for (int f = 0; f < frames; f += (f % step == 0 ? 1 : step - 1)) {
      const scene::Scene s = scene::evaluate(d, params, f);
      renderer().render(s, cached, a);
      whole.render(s, drawn, b);
      ASSERT_EQ(whole.static_primitives(), 0u);
      ASSERT_TRUE(a.rgba == b.rgba)
          << GetParam() << " frame " << f << (transparent ? " transparent" : "") << " with "
          << renderer().static_primitives() << " primitives copied";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPreset, StaticLayerPresets,
                         ::testing::ValuesIn(scene::preset_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// rotating-frame: the world frame, the axis and its sphere lead and stay; the trails and the
// body frame move. From the second frame on, exactly those are copied.
TEST(StaticLayerRotatingFrame, CopiesTheFixedParts) {
  Context context;
  Renderer renderer(context);
  const scene::SceneDescription d = scene::load_scene("rotating-frame");
  const scene::ParameterSet params(d.parameters);
  RenderOptions options;
  options.width = 160;
  options.height = 90;
  Image image;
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
