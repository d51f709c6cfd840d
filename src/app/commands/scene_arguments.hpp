#pragma once
// The arguments every scene-reading subcommand shares: PRESET|FILE.json, --set, --degrees,
// --data.
#include "scene/parameter.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rotviz {

struct SceneArguments {
  std::string scene;
  std::vector<std::string> assignments;
  bool degrees = false;
  std::string text;  // when set, the scene's JSON itself, and `scene` says where it came from
  std::string data{};  // --data FILE: the log every data track of the scene reads instead

  void add_to(CLI::App& app, bool with_assignments);
};

/// A loaded scene with its parameter values.
struct LoadedScene {
  scene::SceneDescription description;
  scene::ParameterSet params;
};

/// Loads the scene and applies the assignments in order; throws SceneError, whose message has
/// the line and column of its place in the file (located()).
LoadedScene load_scene(const SceneArguments& args);

/// The message of `e`, found in the scene of `args` (loading it, or evaluating a frame of it),
/// with "(line L, column C)" after the JSON path of its place when the file has that place
/// (with_location); otherwise the message unchanged.
std::string located(const scene::SceneError& e, const SceneArguments& args);

}  // namespace rotviz
