#include "app/test/suite_init.hpp"

#include "app/test/suite_runner.hpp"
#include "figure/output_directory.hpp"
#include "output/atomic_file.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"
#include "suite/manifest.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

namespace rotviz {

int init_suite(const std::string& dir, const std::vector<std::string>& scene_files, int jobs) {
  namespace fs = std::filesystem;
  using json = nlohmann::ordered_json;  // keys in the order written
  const fs::path manifest = fs::path(dir) / kInitManifest;
  std::error_code ec;
  if (fs::exists(manifest, ec)) {
    throw ManifestError("--init " + dir + ": " + manifest.string() +
                        " already exists; run it with `rotviz test " + manifest.string() +
                        "`, or choose another directory");
  }
  json figures = json::array();
  std::set<std::string> names;
  auto add = [&](const std::string& name, const std::string& scene, const std::string& origin) {
    if (!names.insert(name).second) {
      throw ManifestError("--init: " + origin + " is a second scene named '" + name +
                          "'; figure names must be unique");
    }
    figures.push_back({{"name", name}, {"scene", scene}, {"golden", "goldens/" + name + ".png"}});
  };
  if (scene_files.empty()) {
    for (const std::string& preset : scene::preset_names()) add(preset, preset, "preset " + preset);
  }
  const fs::path base = fs::absolute(dir);
  // Scene files outside DIR: the manifest cannot reach them by itself (docs/hardening.md, paths);
  // the user named them here, so this run allows their folders, and says how to run it again.
  std::set<std::string> outside;
  for (const std::string& file : scene_files) {
    if (fs::path(file).extension() != ".json") {
      throw ManifestError("--init: '" + file + "' is not a scene file (.json)");
    }
    try {
      const std::string name = scene::load_scene(file).name;
      const fs::path relative = fs::absolute(file).lexically_normal().lexically_relative(base);
      add(name, relative.string(), file);
      if (relative.empty() || *relative.begin() == "..") {
        outside.insert(fs::absolute(file).lexically_normal().parent_path().string());
      }
    } catch (const scene::SceneError& e) {
      throw ManifestError(std::string("--init: ") + e.what());
    }
  }
  const json j = {{"defaults", {{"size", "640x360"}}}, {"figures", figures}};
  const std::string text = j.dump(2) + "\n";
  prepare_directory(dir);
  write_atomically(manifest.string(),
                   [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
  std::printf("wrote %s (%zu figures); making their goldens\n",
              scene::printable_text(manifest.string()).c_str(), figures.size());
  SuiteOptions options;
  options.manifest = manifest.string();
  options.jobs = jobs;
  options.update = true;
  options.allow_outside.assign(outside.begin(), outside.end());
  if (!outside.empty()) {
    std::string flags;
    for (const std::string& folder : outside) flags += " --allow-outside " + folder;
    std::printf("its scene files lie outside %s: run it as `rotviz test %s%s`\n",
                scene::printable_text(dir).c_str(),
                scene::printable_text(manifest.string()).c_str(),
                scene::printable_text(flags).c_str());
  }
  return run_suite(options);
}

}  // namespace rotviz
