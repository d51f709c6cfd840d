#pragma once
#include "app/command.hpp"

#include <string>

namespace rotviz {

// `rotviz new NAME.json [--from PRESET]`: a starter scene, or a copy of a preset's source.
Command add_new_command(CLI::App& root);

/// The starter scene `rotviz new` writes for a scene named `name` (a valid scene name): the world
/// frame, a body frame turned about z by the angle parameter, its trail, title, caption and
/// "$schema".
std::string starter_scene(const std::string& name);

}  // namespace rotviz
