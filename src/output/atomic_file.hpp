#pragma once
// Writing a file so that readers see either the old contents or the complete new ones.
#include <functional>
#include <ostream>
#include <string>

namespace rotviz {

/// Writes `path` through `write` into a temporary file in the same directory, flushes it to
/// disk, then renames it over `path`. On any failure the temporary file is removed, `path` is
/// untouched, and OutputError says what failed.
void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);

}  // namespace rotviz
