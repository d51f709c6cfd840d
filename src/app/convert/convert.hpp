#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz convert`: conversions between the lecture's five coordinate systems of SO(3).
Command add_convert_command(CLI::App& root);

}  // namespace rotviz
