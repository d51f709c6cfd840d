#pragma once
// `rotviz test MANIFEST.json`: every figure (or those of --only) checked by worker processes,
// one line each and a summary, the report written, the exit status (0 all passed, 1 any failed;
// a bad manifest or environment throws, which the CLI turns into one line and exit 2).
#include <string>
#include <vector>

namespace rotviz {

struct SuiteOptions {
  std::string manifest;
  int jobs = 1;
  std::vector<std::string> only;  // figure names; empty: all
  std::string report;             // empty: rotviz-report/ beside the manifest
  bool update = false;
  std::vector<std::string> allow_outside;  // --allow-outside: folders the manifest may name too
};

/// Checks every figure before any is rendered (scenes, values, frames, sizes, --only), so a bad
/// manifest writes nothing. Returns the exit status.
int run_suite(const SuiteOptions& options);

}  // namespace rotviz
