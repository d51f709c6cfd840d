#pragma once
// Plays a viewer script: each step becomes the frames of input a user's hand would make
// (move, then press, then release; ctrl+click, then typing, then Enter), fed to the viewer.
#include "app/viewer/ui_script.hpp"
#include "app/viewer/viewer.hpp"

#include <functional>
#include <vector>

namespace rotviz {

/// What a {"wait_reload": MS} step calls: waits up to MS ms for the watched scene file to be
/// saved and reloads the viewer from it (or shows why not); false when nothing was saved.
using ReloadWait = std::function<bool(int timeout_ms)>;

/// Runs `steps` on `viewer`, calling `present` after every frame (a window shows it). Throws
/// UsageError naming the step for a label that is not on screen (listing the
/// visible ones) or a wait_reload that timed out or has no `wait_reload` to call, OutputError
/// for a screenshot that cannot be written.
void run_script(const std::vector<ScriptStep>& steps, Viewer& viewer,
                const std::function<void(const Viewer&)>& present = {},
                const ReloadWait& wait_reload = {});

}  // namespace rotviz
