#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz gallery [-o DIR]`: every preset's still figure, DIR/NAME.png (default renders/).
Command add_gallery_command(CLI::App& root);

}  // namespace rotviz
