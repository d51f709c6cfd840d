#pragma once
// The one reporter of failures: `main` (every subcommand) and the watch loops (`render --watch`,
// `view --watch`) print an error through it, so the line and the exit status are the same
// wherever the failure happens. The exit statuses are documented in docs/cli.md ("Exit status").
#include "app/commands/scene_arguments.hpp"

#include <exception>
#include <string>

namespace rotviz {

/// The exit status of a run that failed with an error of any kind.
constexpr int kErrorStatus = 2;

/// The one line for `e`, without the "rotviz: " prefix, printable (scene::printable_text):
/// a RenderError as "render error: MESSAGE", a scene error with its file's line and column
/// when `scene` names the file it came from, std::bad_alloc as "out of memory", anything else
/// as its message. Precondition: not called for scene::EvaluationStopped (a signal, not an
/// error: its status is interrupted_status).
std::string error_message(const std::exception& e, const SceneArguments* scene = nullptr);

/// Writes "rotviz: " + error_message(e, scene) + suffix on stderr, one line; returns
/// kErrorStatus.
int report_error(const std::exception& e, const SceneArguments* scene = nullptr,
                 const std::string& suffix = "");

}  // namespace rotviz
