#pragma once
// One figure checked, in a worker: rendered, compared with its golden by the two-tier rule of
// `rotviz diff` (output/image_diff), its images written into the report, and with --update its
// golden written when it failed.
#include "render/renderer.hpp"
#include "scene/work_budget.hpp"
#include "suite/figure_result.hpp"
#include "suite/manifest.hpp"

#include <filesystem>

namespace rotviz {

/// Writes into `figures` (REPORT/figures/) NAME.result.png, .golden.png (a copy of the golden's
/// bytes) and .diff.png (difference × 10) as far as they exist, removing older ones that do not.
/// With `update`, a figure that failed (beyond tolerance, size, missing or unreadable golden) gets
/// its golden written from the result, atomically; a passing one is never touched. Errors of
/// the figure itself (its frame cannot be evaluated) are its result; errors writing the report
/// throw OutputError. A stop (`stop`, asked while the frame is evaluated) throws
/// scene::EvaluationStopped before anything is written.
FigureResult check_figure(const Manifest& manifest, const FigureSpec& figure, Renderer& renderer,
                          const Directory& figures, bool update, const scene::StopCheck& stop = {});

}  // namespace rotviz
