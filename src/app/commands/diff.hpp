#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz diff A.png B.png`: image comparison with the regression tests' metrics.
// Exit 0 within tolerance, 1 beyond it or for a size mismatch, 2 on error.
Command add_diff_command(CLI::App& root);

}  // namespace rotviz
