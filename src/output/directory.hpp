#pragma once
// An open directory (issue 31): files are created, read, renamed and removed relative to its
// descriptor (openat, renameat, unlinkat), so what a path named when it was opened is what they
// reach, whatever symbolic link is met or swapped in along that path afterwards.
#include <string>

namespace rotviz {

class Directory {
 public:
  /// Opens the directory `path` names (symbolic links followed: the user named it). Throws
  /// OutputError naming it.
  static Directory open(const std::string& path);
  /// Takes `fd`, an open directory descriptor (O_PATH is enough); `label` names it in messages.
  Directory(int fd, std::string label);
  ~Directory();
  Directory(Directory&& other) noexcept;
  Directory& operator=(Directory&& other) noexcept;
  Directory(const Directory&) = delete;
  Directory& operator=(const Directory&) = delete;

  /// A second descriptor of the same directory.
  Directory duplicate() const;
  /// The directory `name` (one component: no '/', not "." or "..") in this one, made
  /// (0777 & ~umask) when missing and `create`; a symbolic link there is refused, not followed.
  /// Throws OutputError.
  Directory subdirectory(const std::string& name, bool create) const;

  int fd() const { return fd_; }
  const std::string& label() const { return label_; }
  /// "LABEL/NAME", for messages.
  std::string path_of(const std::string& name) const;

 private:
  int fd_ = -1;
  std::string label_;
};

}  // namespace rotviz
