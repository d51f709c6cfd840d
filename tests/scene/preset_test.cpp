// Embedded presets and scene files: every preset loads and evaluates; bad names and files fail
// with a useful message.
#include "scene/scene_error_of.hpp"
#include "scene/preset.hpp"
#include "scene/evaluate.hpp"
#include "scene/scene_error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rotviz::scene {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& name) {
  return rotviz::scene::error_of([&] { load_scene(name); });
}


// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "rotviz-preset-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Presets, NamesAreSortedAndIncludeRotatingFrame) {
  const std::vector<std::string> names = preset_names();
  ASSERT_FALSE(names.empty());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_NE(std::find(names.begin(), names.end(), "rotating-frame"), names.end());
}

TEST(Presets, EachLoadsAndEvaluates) {
  for (const std::string& name : preset_names()) {
    SCOPED_TRACE(name);
    const SceneDescription d = load_scene(name);
    EXPECT_EQ(d.name, name);
    EXPECT_FALSE(d.title.empty());
    EXPECT_FALSE(d.elements.empty());
    for (const ParameterSpec& p : d.parameters) {
      EXPECT_FALSE(p.description.empty()) << "parameter " << p.name << " is undocumented";
    }
    const ParameterSet params(d.parameters);
    const int frames = frame_count(d, params);
    for (int f : {0, still_frame(d, params), frames - 1}) {
      const Scene s = evaluate(d, params, f);
      EXPECT_FALSE(s.primitives.empty()) << "frame " << f;
    }
  }
}

TEST(Presets, UnknownNameSuggestsTheCloseOne) {
  const std::string m = error_of("rotating-frme");
  EXPECT_TRUE(contains(m, "unknown preset 'rotating-frme'")) << m;
  EXPECT_TRUE(contains(m, "did you mean rotating-frame")) << m;
  EXPECT_FALSE(contains(m, "\n")) << m;
  EXPECT_TRUE(contains(error_of("rotating"), "did you mean rotating-frame"));  // a prefix
  const std::string far = error_of("quaternion-zoo");
  EXPECT_TRUE(contains(far, "unknown preset 'quaternion-zoo'")) << far;
  EXPECT_FALSE(contains(far, "did you mean")) << far;
}

TEST(SceneFiles, LoadsAUserFile) {
  TempDir dir;
  const fs::path path = dir / "mine.json";
  write(path, R"({"name": "mine", "elements": [{"type": "sphere"}]})");
  const SceneDescription d = load_scene(path.string());
  EXPECT_EQ(d.name, "mine");
  EXPECT_EQ(d.elements.size(), 1u);
}

TEST(SceneFiles, AFileWithThePresetsTextRendersTheSame) {
  // A user's copy of a preset is the same scene.
  TempDir dir;
  const SceneDescription preset = load_scene("rotating-frame");
  std::ifstream in(fs::path(ROTVIZ_SOURCE_DIR) / "assets/scenes/rotating-frame.json");
  ASSERT_TRUE(in) << "preset source not found";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write(dir / "copy.json", text);
  const SceneDescription copy = load_scene((dir / "copy.json").string());
  const ParameterSet pp(preset.parameters), cp(copy.parameters);
  const Scene a = evaluate(preset, pp, 7), b = evaluate(copy, cp, 7);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (std::size_t i = 0; i < a.primitives.size(); ++i) {
    EXPECT_EQ(a.primitives[i].index(), b.primitives[i].index());
  }
}

TEST(SceneFiles, MalformedFileNamesThePathAndPosition) {
  TempDir dir;
  const fs::path path = dir / "broken.json";
  write(path, "{\n  \"name\": \"b\",\n  \"elements\": [\n    {\"type\": \"sphere\",}\n  ]\n}\n");
  const std::string m = error_of(path.string());
  EXPECT_TRUE(contains(m, path.string())) << m;
  EXPECT_TRUE(contains(m, "line 4, column 23")) << m;  // the '}' after the trailing comma
}

TEST(SceneFiles, MissingDirectoryAndOversizedFiles) {
  TempDir dir;
  std::string m = error_of((dir / "absent.json").string());
  EXPECT_TRUE(contains(m, "absent.json")) << m;
  EXPECT_TRUE(contains(m, "does not exist")) << m;
  fs::create_directory(dir / "folder.json");
  m = error_of((dir / "folder.json").string());
  EXPECT_TRUE(contains(m, "not a regular file")) << m;
  const fs::path big = dir / "big.json";
  {
    std::ofstream out(big, std::ios::binary);
    out << R"({"name": "big", "description": ")" << std::string(kMaxSceneFileBytes, 'x') << "\"}";
  }
  m = error_of(big.string());
  EXPECT_TRUE(contains(m, "limit")) << m;
}

}  // namespace
}  // namespace rotviz::scene
