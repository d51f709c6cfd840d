#include "app/commands/scene_arguments.hpp"

#include "scene/preset.hpp"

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

LoadedScene load_scene(const SceneArguments& args) {
  LoadedScene loaded{args.text.empty() ? scene::load_scene(args.scene)
                                        : scene::parse_scene(args.text, args.scene),
                     scene::ParameterSet({})};
  loaded.params = scene::ParameterSet(loaded.description.parameters);
  for (const std::string& a : args.assignments) loaded.params.set(a, args.degrees);
  return loaded;
}

}  // namespace rotviz
