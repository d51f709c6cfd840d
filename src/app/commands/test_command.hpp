#pragma once
#include "app/command.hpp"

namespace rotviz {

// `rotviz test MANIFEST.json [-j N] [--only NAME...] [--report DIR] [--update]` and
// `rotviz test --init DIR [SCENE.json...]`: image-regression tests of a set of figures
// (src/app/test/, docs/testing.md). Exit 0 all passed, 1 any failed, 2 bad manifest or
// environment.
Command add_test_command(CLI::App& root);

}  // namespace rotviz
