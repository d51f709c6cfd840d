#pragma once
// A finished run of `rotviz test`: the figures checked (in manifest order) with their
// results, what the report writers and the summary line read.
#include "suite/figure_result.hpp"
#include "suite/manifest.hpp"

#include <string>
#include <vector>

namespace rotviz {

struct SuiteRun {
  const Manifest* manifest = nullptr;
  std::vector<const FigureSpec*> figures;
  std::vector<FigureResult> results;  // results[i] is figures[i]'s
  std::string renderer, version;
  std::string title;  // the report's heading; empty: "rotviz test: MANIFEST"
  double seconds = 0;

  /// Figures with this status_word ("pass", "fail", "error", "updated").
  int count(const char* status) const;
};

}  // namespace rotviz
