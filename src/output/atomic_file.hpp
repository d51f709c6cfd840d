#pragma once
// Writing a file so that readers see either the old contents or the complete new ones.
#include "output/directory.hpp"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace rotviz {

/// The start of the temporary file's name for `name`: "." + NAME + ".", NAME cut (at a UTF-8
/// character's start) so that the prefix and its 6 random characters fit in one file name of
/// NAME_MAX (255) bytes: a target of 255 bytes gets a temporary of 255.
std::string temporary_prefix(const std::string& name);

/// A temporary file beside `target` (same directory, so the rename is atomic; hidden name
/// temporary_prefix(NAME) + 6 random letters and digits), removed on destruction unless it was
/// renamed over the target. It is created with the mode 0666 & ~umask, as open(2) makes a new
/// file; when it replaces a regular file, it takes that file's mode first.
class TemporaryFile {
 public:
  /// Creates the file beside `target` (its directory's path followed as given). Throws
  /// OutputError naming `target` if it cannot be created.
  explicit TemporaryFile(std::string target);
  /// Creates the file in `dir` for the target `name` (one component, no '/').
  TemporaryFile(const Directory& dir, std::string name);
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
  void create();

  Directory dir_;
  std::string name_;    // the target's name in dir_
  std::string temp_;    // the temporary's name in dir_
  std::string target_;  // dir_.path_of(name_), for messages
  std::string path_;    // dir_.path_of(temp_)
  int fd_ = -1;
  bool renamed_ = false;
};

/// Writes `path` through `write` into a TemporaryFile, flushes it, then renames it over `path`.
/// On any failure the temporary file is removed, `path` is untouched, and OutputError says what
/// failed.
void write_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);
/// The same for the file `name` in `dir`.
void write_atomically(const Directory& dir, const std::string& name,
                      const std::function<void(std::FILE*)>& write);

/// Removes from `dir` the temporaries a killed writer of the files `names` left behind (each
/// temporary_prefix(NAME) + 6 letters and digits, a regular file): those only, no other file.
/// Returns how many it removed.
int remove_stale_temporaries(const Directory& dir, const std::vector<std::string>& names);

}  // namespace rotviz
