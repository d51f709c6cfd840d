#pragma once
// The report's junit.xml, in the JUnit XML format that GitLab, Jenkins and GitHub's test
// reporters read: one <testsuite> for the manifest, one <testcase> per figure; a failed figure
// has a <failure> with its statistics, a figure that could not be rendered an <error>.
#include "suite/suite_run.hpp"

#include <string>

namespace rotviz {

std::string report_junit(const SuiteRun& run);

}  // namespace rotviz
