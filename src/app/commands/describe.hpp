#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz describe PRESET|FILE.json`: what the scene shows and its parameters.
Command add_describe_command(CLI::App& root);

}  // namespace rotviz
