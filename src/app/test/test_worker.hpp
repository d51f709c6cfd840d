#pragma once
// A worker process of `rotviz test -j N` (the same binary, `rotviz test MANIFEST --worker`):
// one OSMesa context and renderer for its life, figures checked one at a time as the runner
// asks. Processes rather than threads: Dear ImGui's current context, which the text overlay
// switches for every frame, is one global of the process, so two renderers could not draw text
// in two threads of one process at once.
//
// Protocol (stdin and stdout, one line each): the worker first writes {"renderer": …,
// "version": …}; then for each line "I" it reads (a figure's index in the manifest) it writes
// that figure's FigureResult (figure_result.hpp). It exits at the end of its input.
#include <filesystem>
#include <string>
#include <vector>

namespace rotviz {

/// Runs the worker; returns its exit status (2 when the manifest or the context fails).
/// `report` and `allow_outside` as the runner was given them (report_directory.hpp).
int run_test_worker(const std::string& manifest, const std::string& report,
                    const std::vector<std::string>& allow_outside, bool update);

}  // namespace rotviz
