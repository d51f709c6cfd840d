#pragma once
// `rotviz --version`: the project version, the git revision it was built from, and the OpenGL
// renderer that OSMesa gives on this machine (GL_RENDERER and GL_VERSION of a real context).
#include <CLI/CLI.hpp>

#include <string>

namespace rotviz {

/// The text `rotviz --version` prints. The first line is "rotviz VERSION" (help2man reads it for
/// the man page). A machine where OSMesa gives no context prints why on the renderer line.
std::string version_text();

/// Adds --version to the root command; its parse throws CLI::CallForVersion with version_text().
void add_version_flag(CLI::App& root);

}  // namespace rotviz
