#include "app/test/report_directory.hpp"

#include "figure/output_directory.hpp"

namespace rotviz {

Directory open_report_directory(const Manifest& manifest, const std::string& report) {
  if (report.empty()) return manifest.files->open_directory("rotviz-report", true);
  prepare_directory(report);
  return Directory::open(report);
}

Directory open_report_figures(const Directory& report) {
  return report.subdirectory("figures", true);
}

}  // namespace rotviz
