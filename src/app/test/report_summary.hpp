#pragma once
// The report's summary.json, for programs: the counts, the renderer, and for each figure its
// status, verdict, statistics, tolerance and images (paths relative to the report).
#include "suite/suite_run.hpp"

#include <string>

namespace rotviz {

std::string report_summary(const SuiteRun& run);

}  // namespace rotviz
