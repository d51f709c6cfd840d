#pragma once
// `rotviz view PRESET|FILE.json`: the interactive viewer in a window, or headless, driven by a
// script through the real controls (docs/cli.md, "rotviz view").
#include "app/command.hpp"

namespace rotviz {

Command add_view_command(CLI::App& root);

}  // namespace rotviz
