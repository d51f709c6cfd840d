#pragma once
// A finished run of `rotviz test`: the figures checked (in manifest order) with their
// results, what the report writers and the summary line read.
#include "app/test/figure_result.hpp"
#include "app/test/manifest.hpp"

#include <ctime>
#include <string>
#include <vector>

namespace rotviz {

struct SuiteRun {
  const Manifest* manifest = nullptr;
  std::vector<const FigureSpec*> figures;
  std::vector<FigureResult> results;  // results[i] is figures[i]'s
  std::string renderer, version;
  double seconds = 0;
  std::time_t started = 0;  // when the run began (the JUnit testsuite's timestamp)
  // The report directory relative to the manifest's folder, the one base of every path the
  // report's text names (a golden as the manifest writes it, the report's images): junit.xml's
  // and index.html's (docs/testing.md, "Paths in the report").
  std::string report;

  /// A file of the report directory (e.g. "figures/a.diff.png") as a path from that base.
  std::string from_base(const std::string& in_report) const;

  /// Figures with this status_word ("pass", "fail", "error", "updated").
  int count(const char* status) const;
};

}  // namespace rotviz
