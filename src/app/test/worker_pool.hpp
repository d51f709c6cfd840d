#pragma once
// The runner's side of `rotviz test -j N`: N worker processes (test_worker.hpp), each handed
// the next figure as soon as it has answered the last, the results delivered in manifest
// order whatever order they finish in.
#include "app/process/interrupt_signals.hpp"
#include "suite/figure_result.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rotviz {

struct PoolRun {
  std::vector<FigureResult> results;  // one per index given, in that order
  std::string renderer, version;      // the workers' GL_RENDERER and GL_VERSION
  int signal = 0;                     // a stop signal received (the results are then partial)
};

/// Checks the figures `indices` (of the manifest the workers read) with min(jobs, count)
/// workers started as `worker_argv`. `on_result(i, result)` is called for i = 0, 1, … in order,
/// on some thread, one call at a time. A worker that dies is replaced; its figure's result is
/// an error saying how it ended. Throws std::runtime_error when no worker starts (the
/// environment: no OSMesa context), with the worker's last stderr line.
PoolRun run_worker_pool(const std::vector<std::string>& worker_argv,
                        const std::vector<std::size_t>& indices, int jobs,
                        const std::function<void(std::size_t, const FigureResult&)>& on_result,
                        InterruptSignals& signals);

}  // namespace rotviz
