#pragma once
// One image against its golden, as `rotviz test` and the pytest plugin check it: the verdict by
// the two-tier rule of `rotviz diff` (output/image_diff), the statistics, and the report's images
// of the figure written into REPORT/figures/.
#include "output/directory.hpp"
#include "suite/figure_result.hpp"
#include "suite/manifest.hpp"

#include <functional>

namespace rotviz {

/// Removes the report's images of `figure` from `figures` (NAME.golden.png, .result.png,
/// .diff.png), so that none of an earlier run is left beside a new result.
void remove_report_images(const Directory& figures, const FigureSpec& figure);

/// Compares `actual` with the golden `open_golden` opens (a descriptor, taken over and closed;
/// -1: there is none) by `figure.tolerance`, and writes into `figures` NAME.result.png,
/// NAME.golden.png (a copy of the golden's bytes, the same file that was decoded) and
/// NAME.diff.png (difference × 10, when the pixels differ), removing older ones first. A golden
/// that cannot be opened, read or decoded (`open_golden` throwing OutputError too) is
/// Verdict::unreadable_golden with the reason in `message`. Leaves `updated` and `seconds` to the
/// caller. Errors writing the report throw OutputError.
FigureResult compare_with_golden(const Image& actual, const FigureSpec& figure,
                                 const std::function<int()>& open_golden, const Directory& figures);

}  // namespace rotviz
