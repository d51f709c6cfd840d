#pragma once
// Preset scenes: the JSON files under assets/scenes/, embedded at build time.
#include "scene/scene_description.hpp"
#include "scene/scene_limits.hpp"

#include <string>
#include <vector>

namespace rotviz::scene {

/// Names of the embedded presets, sorted.
std::vector<std::string> preset_names();

/// Loads a preset by name, or a scene file when `name_or_path` ends in ".json" or names an
/// existing file. Throws SceneError: an unknown preset lists the closest names; an unreadable
/// or oversized file says so. A scene file's data tracks open their logs through `files`; a
/// preset's read the logs built into the binary (or `files.given`).
SceneDescription load_scene(const std::string& name_or_path, const DataFiles& files = {});

/// The JSON source of the preset `name`; throws SceneError for an unknown name (listing the
/// closest names).
std::string preset_source(const std::string& name);

}  // namespace rotviz::scene
