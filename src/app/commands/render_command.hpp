#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz render PRESET|FILE.json`: one frame to a PNG file, or a range of frames to a
// directory of frame_%05d.png.
Command add_render_command(CLI::App& root);

}  // namespace rotviz
