#pragma once
// Plays a viewer script: each step becomes the frames of input a user's hand would make
// (move, then press, then release; ctrl+click, then typing, then Enter), fed to the viewer.
#include "app/viewer/ui_script.hpp"
#include "app/viewer/viewer.hpp"

#include <functional>
#include <vector>

namespace rotviz {

/// Runs `steps` on `viewer`, calling `present` after every frame (a window shows it). Throws
/// std::invalid_argument naming the step for a label that is not on screen (listing the
/// visible ones), OutputError for a screenshot that cannot be written.
void run_script(const std::vector<ScriptStep>& steps, Viewer& viewer,
                const std::function<void(const Viewer&)>& present = {});

}  // namespace rotviz
