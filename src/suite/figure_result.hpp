#pragma once
// The outcome of one figure of `rotviz test`: its verdict by the two-tier rule of `rotviz diff`,
// the statistics, and the report's images. A worker process sends it to the runner as one line
// of JSON.
#include "output/image_diff.hpp"
#include "suite/manifest.hpp"

#include <string>

namespace rotviz {

enum class Verdict {
  identical,         // tier 1: equal pixel hashes
  within_tolerance,  // tier 2 passed
  beyond_tolerance,  // tier 2 failed
  size_mismatch,
  missing_golden,
  unreadable_golden,
  error,  // the figure could not be rendered
};

/// "identical", "within tolerance", …
const char* to_string(Verdict verdict);
inline bool passed(Verdict v) {
  return v == Verdict::identical || v == Verdict::within_tolerance;
}

struct FigureResult {
  Verdict verdict = Verdict::error;
  DiffResult diff;            // when both images exist and have the same size
  int width = 0, height = 0;  // the rendered image
  int golden_width = 0, golden_height = 0;
  std::string message;        // error: what went wrong; unreadable_golden: why
  bool golden_image = false;  // the report holds figures/NAME.golden.png
  bool diff_image = false;    // … and figures/NAME.diff.png
  bool updated = false;       // --update wrote the golden
  double seconds = 0;
};

/// "pass", "fail" or "error" (JUnit's and summary.json's words); an updated figure is "updated".
const char* status_word(const FigureResult& r);

/// One line saying why the figure passed or failed, e.g. "largest difference 87, 1234 pixels
/// (0.535%) beyond 3 levels (at most 0.010% allowed), RMS 3.20"; `manifest` is named in the
/// hint of a missing golden.
std::string explain(const FigureResult& r, const FigureSpec& figure, const Manifest& manifest);

/// The report's images of a figure, relative to the report directory.
std::string report_image(const FigureSpec& figure, const char* kind);  // "golden", "result", "diff"
/// The same image's name in the report's figures/ directory.
std::string report_image_name(const FigureSpec& figure, const char* kind);

/// The worker's line (without '\n') and its reading; from_json_line throws std::runtime_error
/// for a line that is not one.
std::string to_json_line(const FigureResult& r);
FigureResult from_json_line(const std::string& line);

}  // namespace rotviz
