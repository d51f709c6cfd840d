#include "app/commands/scene_arguments.hpp"

#include "app/commands/json_location.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace rotviz {

void SceneArguments::add_to(CLI::App& app, bool with_assignments) {
  app.add_option("scene", scene, "preset name (see `rotviz list`) or scene file ending in .json")
      ->required();
  if (!with_assignments) return;
  app.add_option("--set", assignments, "override a parameter: name=value (repeatable)")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  app.add_flag("--degrees", degrees, "read angle parameters given with --set in degrees");
}

namespace {

// The JSON of the scene an error was found in, read again (only then); empty for a preset.
std::string scene_text(const SceneArguments& args) {
  if (!args.text.empty()) return args.text;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(args.scene, ec) ||
      std::filesystem::file_size(args.scene, ec) > scene::kMaxSceneFileBytes || ec) {
    return "";
  }
  std::ifstream in(args.scene, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

LoadedScene load_scene(const SceneArguments& args) {
  try {
    LoadedScene loaded{args.text.empty() ? scene::load_scene(args.scene)
                                         : scene::parse_scene(args.text, args.scene),
                       scene::ParameterSet({})};
    loaded.params = scene::ParameterSet(loaded.description.parameters);
    for (const std::string& a : args.assignments) loaded.params.set(a, args.degrees);
    // Every command needs the frame count: a timeline that cannot give one fails here, located,
    // before anything is printed or rendered.
    scene::frame_count(loaded.description, loaded.params);
    return loaded;
  } catch (const scene::SceneError& e) {
    const std::string message = located(e, args);
    if (message == e.what()) throw;
    throw scene::SceneError(message);
  }
}

std::string located(const scene::SceneError& e, const SceneArguments& args) {
  // "FILE.elements[0].style: ..." gains "(line L, column C)" after its path.
  return with_location(e.what(), args.scene, scene_text(args));
}

}  // namespace rotviz
