#include "app/commands/scene_arguments.hpp"

#include "app/commands/json_location.hpp"
#include "figure/scene_files.hpp"
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rotviz {

void SceneArguments::add_to(CLI::App& app, bool with_assignments) {
  app.add_option("scene", scene, "preset name (see `rotviz list`) or scene file ending in .json")
      ->required();
  app.add_option("--data", data,
                 "a recorded log that the scene's data tracks read instead of their own, its "
                 "format told by extension and first line (docs/recorded-orientations.md): "
                 "`render trajectory --data flight.txt`")
      ->type_name("FILE");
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

// A scene file's data tracks open their logs inside the file's folder only; --data is the user's
// own and opened as given.
scene::DataFiles data_files(const SceneArguments& args) {
  std::error_code ec;
  scene::DataFiles files = !args.text.empty() || std::filesystem::is_regular_file(args.scene, ec)
                               ? confined_data_files(args.scene)
                               : scene::DataFiles{};
  files.given = args.data;
  return files;
}

}  // namespace

LoadedScene load_scene(const SceneArguments& args) {
  try {
    const scene::DataFiles files = data_files(args);
    LoadedScene loaded{args.text.empty() ? scene::load_scene(args.scene, files)
                                         : scene::parse_scene(args.text, args.scene, files),
                       scene::ParameterSet({})};
    for (const scene::RotationTrack& t : loaded.description.timeline.rotation_tracks) {
      if (!t.data) continue;
      for (const std::string& w : t.data->warnings)
        std::fprintf(stderr, "rotviz: %s\n", scene::printable_text(w).c_str());
    }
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
