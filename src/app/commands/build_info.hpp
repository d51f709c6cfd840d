#pragma once
// What was built: the project's version (CMakeLists.txt's project()) and the git revision of the
// source at build time ("unknown" outside a git work tree). Defined by a source that
// cmake/build_info.cmake generates on every build.

namespace rotviz {

const char* project_version();  // e.g. "0.1.0"
const char* git_revision();     // `git describe --always --dirty`, e.g. "53b5c47abcde-dirty"

}  // namespace rotviz
