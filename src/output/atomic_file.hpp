#pragma once
// Writing a file so that readers see either the old contents or the complete new ones.
#include <cstdio>
#include <functional>
#include <string>

namespace rotviz {

/// A temporary file beside `target` (same directory, so the rename is atomic; hidden name
/// .TARGET.XXXXXX; mode 0644), removed on destruction unless it was renamed over the target.
class TemporaryFile {
 public:
  /// Creates the file. Throws OutputError naming `target` if it cannot be created.
  explicit TemporaryFile(std::string target);
  ~TemporaryFile();  // removes the file unless rename_to_target() succeeded
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  /// The open file descriptor, now the caller's to close (or -1 if already taken).
  int release_fd();
  /// Renames the file over the target. Throws OutputError (the temporary is then removed).
  void rename_to_target();

 private:
  std::string target_;
  std::string path_;
  int fd_ = -1;
  bool renamed_ = false;
};

/// Writes `path` through `write` into a TemporaryFile, flushes it, then renames it over `path`.
/// On any failure the temporary file is removed, `path` is untouched, and OutputError says what
/// failed.
void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);

}  // namespace rotviz
