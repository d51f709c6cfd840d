#pragma once
// Where `rotviz test` writes its report (issue 31): the directory --report names, or
// rotviz-report/ in the manifest's folder, reached through the manifest's confinement, so that a
// repository that commits `rotviz-report -> ../elsewhere` cannot make CI write there.
#include "output/directory.hpp"
#include "suite/manifest.hpp"

#include <string>

namespace rotviz {

/// The report directory, made when missing: `report` as the command line gives it (followed as
/// given: the user named it), or with `report` empty, rotviz-report/ in the manifest's folder,
/// refused when a link there leads outside the permitted folders. Throws OutputError.
Directory open_report_directory(const Manifest& manifest, const std::string& report);

/// Its figures/ directory, made when missing; a symbolic link there is refused.
Directory open_report_figures(const Directory& report);

}  // namespace rotviz
