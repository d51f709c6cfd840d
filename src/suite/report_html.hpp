#pragma once
// The report's index.html: one row per figure (failures first), its status, golden | result |
// difference × 10, and the statistics; a "failures only" view with no JavaScript (CSS :target:
// index.html#failures), and nothing fetched from the network.
#include "suite/suite_run.hpp"

#include <string>

namespace rotviz {

std::string report_html(const SuiteRun& run);

}  // namespace rotviz
