#include "app/test/suite_run.hpp"

#include <algorithm>
#include <cstring>

namespace rotviz {

std::string SuiteRun::from_base(const std::string& in_report) const {
  return report == "." ? in_report : report + "/" + in_report;
}

int SuiteRun::count(const char* status) const {
  return static_cast<int>(std::count_if(results.begin(), results.end(), [&](const FigureResult& r) {
    return std::strcmp(status_word(r), status) == 0;
  }));
}

}  // namespace rotviz
