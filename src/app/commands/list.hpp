#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz list`: the presets, one line each.
Command add_list_command(CLI::App& root);

}  // namespace rotviz
