// Image-regression tests: every preset's still figure and chosen frames and variants of the
// presets, rendered through the same code as `rotviz render`, compared with the goldens in
// tests/goldens/ by the same code as `rotviz diff`.
//
// Regenerate on purpose with  ROTVIZ_UPDATE_GOLDENS=1 ctest --test-dir build -R Golden
// and look at every image before committing it.
#include "output/image_diff.hpp"
#include "output/png.hpp"
#include "gl_suite.hpp"
#include "render/context.hpp"
#include "render/renderer.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

// The frame of a GoldenCase that means the preset's still figure (its timeline's "still").
constexpr int kStill = -1;

struct GoldenCase {
  std::string name;  // golden file stem
  std::string preset;
  std::vector<std::string> assignments;
  int frame;  // or kStill
  bool transparent;
  bool text = false;  // labels, title and caption (the geometry goldens are drawn without)
};

std::ostream& operator<<(std::ostream& os, const GoldenCase& c) { return os << c.name; }

bool updating() {
  const char* v = std::getenv("ROTVIZ_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

// gtest names allow only letters, digits and '_'.
std::string golden_test_name(const ::testing::TestParamInfo<GoldenCase>& param) {
  std::string n = param.param.name;
  for (char& ch : n) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return n;
}

class Golden : public GlSuite<::testing::TestWithParam<GoldenCase>> {
 protected:
  static Image render(const GoldenCase& c) {
    const scene::SceneDescription d = scene::load_scene(c.preset);
    scene::ParameterSet params(d.parameters);
    if (!c.text) {
      params.set("labels=false", false);
      params.set("title=false", false);
    }
    for (const std::string& a : c.assignments) params.set(a, false);
    RenderOptions options;
    options.width = 640;
    options.height = 360;
    options.transparent = c.transparent;
    const int frame = c.frame == kStill ? scene::still_frame(d, params) : c.frame;
    Image image;
    renderer().render(scene::evaluate(d, params, frame), options, image);
    return image;
  }

};


TEST_P(Golden, MatchesReference) {
  const GoldenCase& c = GetParam();
  const Image actual = render(c);
  const fs::path golden = fs::path(ROTVIZ_GOLDEN_DIR) / (c.name + ".png");
  if (updating()) {
    save_png(golden.string(), actual);
    std::ofstream(fs::path(ROTVIZ_GOLDEN_DIR) / "RENDERER.txt")
        << context().renderer() << "\n" << context().version() << "\n";
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(fs::exists(golden))
      << "missing golden " << golden << ": create it with\n  ROTVIZ_UPDATE_GOLDENS=1 ctest "
      << "--test-dir build -R Golden\nand look at it before committing it";
  const Image expected = load_png(golden.string()).image;
  const DiffResult r = compare(actual, expected, DiffTolerance{});
  if (!r.pass) {
    const fs::path out = fs::path(ROTVIZ_TEST_OUTPUT_DIR);
    fs::create_directories(out);
    const std::string stem = (out / c.name).string();
    save_png(stem + ".actual.png", actual);
    save_png(stem + ".expected.png", expected);
    if (r.same_size) save_png(stem + ".diff.png", diff_strip(actual, expected));
    ADD_FAILURE() << c.name << " differs from " << golden << ": largest channel difference "
                  << r.largest << ", " << r.beyond << " pixels (" << 100 * r.fraction
                  << "%) beyond tolerance, RMS " << r.rms << "\n  actual:   " << stem
                  << ".actual.png\n  expected: " << stem << ".expected.png\n  diff:     " << stem
                  << ".diff.png\n  renderer now: " << context().renderer();
  }
}

INSTANTIATE_TEST_SUITE_P(
    RotatingFrame, Golden,
    ::testing::Values(
        GoldenCase{"rotating-frame_f000", "rotating-frame", {}, 0, false},
        GoldenCase{"rotating-frame_f036", "rotating-frame", {}, 36, false},
        GoldenCase{"rotating-frame_f090", "rotating-frame", {}, 90, false},
        GoldenCase{"rotating-frame_f036_transparent", "rotating-frame", {}, 36, true},
        GoldenCase{"rotating-frame_f036_ortho", "rotating-frame", {"camera.projection=orthographic"}, 36, false},
        GoldenCase{"rotating-frame_f090_ortho_transparent", "rotating-frame",
                   {"camera.projection=orthographic"}, 90, true},
        GoldenCase{"rotating-frame_axis-x_quarter", "rotating-frame",
                   {"axis=1,0,0", "frames=4", "trails=false"}, 1, false}),
    golden_test_name);

// The Euler gimbals (issue 4): the approach to the singularity for ZYZ (proper), XYZ
// (Tait-Bryan) and the extrinsic xyz (drawn as the intrinsic ZYX), with the singular frame; the
// singular family (still and sliding); the two branches.
INSTANTIATE_TEST_SUITE_P(
    EulerGimbal, Golden,
    ::testing::Values(
        GoldenCase{"euler-gimbal_ZYZ_f000", "euler-gimbal", {}, 0, false},
        GoldenCase{"euler-gimbal_ZYZ_f100", "euler-gimbal", {}, 100, false},
        GoldenCase{"euler-gimbal_ZYZ_f120_singular", "euler-gimbal", {}, 120, false},
        GoldenCase{"euler-gimbal_XYZ_f060", "euler-gimbal", {"sequence=XYZ"}, 60, false},
        GoldenCase{"euler-gimbal_XYZ_f120_singular", "euler-gimbal", {"sequence=XYZ"}, 120, false},
        GoldenCase{"euler-gimbal_xyz_f000", "euler-gimbal", {"sequence=xyz"}, 0, false},
        GoldenCase{"euler-gimbal_xyz_f120_singular", "euler-gimbal", {"sequence=xyz"}, 120, false},
        GoldenCase{"euler-gimbal-family_ZYZ", "euler-gimbal-family", {}, 0, false},
        GoldenCase{"euler-gimbal-family_XYZ_f022", "euler-gimbal-family", {"sequence=XYZ"}, 22,
                   false},
        GoldenCase{"euler-branches_ZYZ", "euler-branches", {}, 0, false},
        GoldenCase{"euler-branches_XYZ", "euler-branches", {"sequence=XYZ"}, 0, false}),
    golden_test_name);

// The orbit on the sphere (issue 5): the hidden-line convention (back parts faint and dashed
// behind the translucent sphere), at the still and the last frame, with the family of orbits,
// orthographic, and on a transparent background.
INSTANTIATE_TEST_SUITE_P(
    ExpMapSphere, Golden,
    ::testing::Values(
        GoldenCase{"exp-map-sphere_f066", "exp-map-sphere", {}, 66, false},
        GoldenCase{"exp-map-sphere_family_f095", "exp-map-sphere", {"family=true"}, 95, false},
        GoldenCase{"exp-map-sphere_ortho_transparent_f040", "exp-map-sphere",
                   {"camera.projection=orthographic"}, 40, true},
        GoldenCase{"interpolation-sphere_f089", "interpolation-sphere", {}, 89, false},
        GoldenCase{"interpolation-sphere_f045", "interpolation-sphere", {}, 45, false},
        GoldenCase{"sphere-atlas", "sphere-atlas", {}, 0, false},
        GoldenCase{"sphere-atlas_ortho_transparent", "sphere-atlas",
                   {"camera.projection=orthographic", "camera.azimuth=-60*deg"}, 0, true}),
    golden_test_name);

// Text (issue 6): the readout panel with and without the singularity warning, and labels fading
// behind the sphere (labels, title and caption at the stills are in Stills below).
INSTANTIATE_TEST_SUITE_P(
    Labelled, Golden,
    ::testing::Values(
        GoldenCase{"labelled_rotating-frame_readout_transparent", "rotating-frame",
                   {"readout=true"}, 36, true, true},
        GoldenCase{"labelled_euler-gimbal_ZYZ_f100_readout", "euler-gimbal", {"readout=true"}, 100,
                   false, true},
        GoldenCase{"labelled_euler-gimbal_XYZ_f120_singular_readout", "euler-gimbal",
                   {"sequence=XYZ", "readout=true"}, 120, false, true},
        GoldenCase{"labelled_exp-map-sphere_f066", "exp-map-sphere", {}, 66, false, true}),
    golden_test_name);

// Every preset's still figure as `rotviz gallery` draws it (default parameters, labels, title
// and caption, the timeline's still frame), one case per preset in the embedded registry (the
// list of `rotviz list`): a new preset fails here until its golden is made and looked at. These
// include the lecture figures (issue 8) and rotating-frame's labelled frame 36.
std::vector<GoldenCase> still_cases() {
  std::vector<GoldenCase> cases;
  for (const std::string& name : scene::preset_names()) {
    cases.push_back(GoldenCase{"still_" + name, name, {}, kStill, false, true});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Stills, Golden, ::testing::ValuesIn(still_cases()), golden_test_name);

// The other way round: every still golden belongs to a preset, so a renamed or removed preset
// leaves no stale image behind.
TEST(StillGoldens, EachBelongsToAPreset) {
  const std::vector<std::string> presets = scene::preset_names();
  int count = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(ROTVIZ_GOLDEN_DIR)) {
    const std::string file = e.path().filename().string();
    if (file.rfind("still_", 0) != 0 || e.path().extension() != ".png") continue;
    const std::string preset = e.path().stem().string().substr(6);
    EXPECT_TRUE(std::find(presets.begin(), presets.end(), preset) != presets.end())
        << e.path() << " is the still of no preset named " << preset;
    ++count;
  }
  EXPECT_GT(count, 0);
}

// design.md's policy pins llvmpipe in tests; the goldens were made with the same pin.
TEST_F(Golden, RendererIsPinned) {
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
TEST_F(Golden, RenderingIsDeterministic) {
  const GoldenCase c{"determinism", "rotating-frame", {}, 36, false};
  const Image first = render(c);
  const Image second = render(c);
  render(GoldenCase{"other", "rotating-frame", {"camera.projection=orthographic"}, 90, true});
  const Image third = render(c);
  EXPECT_EQ(pixel_hash(first), pixel_hash(second));
  EXPECT_EQ(first.rgba, third.rgba);
}

// A transparent render keeps straight alpha: background alpha 0, fully covered pixels 255,
// and an opaque pixel has the same colour as in the white-background render.
TEST_F(Golden, TransparentBackgroundIsStraightAlpha) {
  const Image white = render({"w", "rotating-frame", {}, 36, false});
  const Image clear = render({"c", "rotating-frame", {}, 36, true});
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

}  // namespace
}  // namespace rotviz
