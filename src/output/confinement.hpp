#pragma once
// Paths a file names, kept inside the folders it may name (issue 31): a manifest of `rotviz test`
// names scenes, goldens and its report directory, and the one who wrote it must not reach
// beyond its own folder (and the folders the command line adds with --allow-outside).
//
// Each path is walked one component at a time from an open descriptor of a permitted folder:
// openat(O_PATH | O_NOFOLLOW) per component, so the kernel never follows a symbolic link on
// its own; a link met is read (readlinkat) and its target walked the same way, from the
// directory the link is in (a relative target) or from the permitted folder that holds it (an
// absolute one). ".." pops the walk; above a permitted folder, or at a link whose target lies in
// none, the path is refused. This is RESOLVE_BENEATH done in user space: Debian 12's glibc 2.36
// has no openat2() wrapper, and the walk works on every kernel (one code path, tested), where
// openat2 would need a second one for kernels before 5.6.
#include "output/directory.hpp"

#include <string>
#include <utility>
#include <vector>

namespace rotviz {

class Confinement {
 public:
  /// `home`: the folder relative paths start from, and the first a path may lie in (`home_role`
  /// names it in messages, e.g. "the manifest's folder"); `allowed`: more folders a path may lie
  /// in. Each is opened now, its own symbolic links followed: the user named them. Throws
  /// OutputError. `remedy` ends the message of a path that leaves them (how the user may allow
  /// it; empty: nothing said).
  Confinement(const std::string& home, std::string home_role,
              const std::vector<std::string>& allowed,
              std::string remedy = "only the command line can allow a folder: --allow-outside DIR");

  /// Refuses (OutputError) a path that is empty or holds a NUL or another control character
  /// (U+0000..001F, U+007F..009F): no file name of a manifest needs one, and a NUL would cut the
  /// path the kernel sees short of the one checked.
  static void check_characters(const std::string& path);

  /// An open descriptor (O_RDONLY, the caller's to close) of the regular file `path` names, or
  /// -1 when it (or a directory on its way) does not exist. Throws OutputError when the path
  /// leaves the permitted folders or names something else than a regular file.
  int open_file(const std::string& path) const;
  /// The directory `path` names, made (0777 & ~umask, each missing component) when `create`.
  Directory open_directory(const std::string& path, bool create) const;
  /// The directory that holds the last component of `path`, and that component: what a writer
  /// of `path` needs (renameat replaces a link there, never follows it). Its directories are made
  /// when `create`. Throws OutputError, also for a path whose last component is "." or "..".
  std::pair<Directory, std::string> parent_of(const std::string& path, bool create) const;
  /// Whether `path` stays inside the permitted folders as far as it exists (a missing directory
  /// ends the walk: what is not there cannot lead elsewhere). Throws OutputError when it leaves.
  void check(const std::string& path) const;

  const std::string& home_label() const { return roots_.front().label; }

 private:
  struct Root {
    std::string absolute;  // canonical
    std::string label;     // as given
    Directory dir;
  };
  enum class Want { file, directory, parent, check };
  struct Found {
    Directory dir;  // the file's directory (file, parent), or the directory itself
    std::string name;
    int fd = -1;  // Want::file: the open file, or -1 when missing
  };
  Found walk(const std::string& path, Want want, bool create) const;

  std::string home_role_;
  std::string remedy_;
  std::vector<Root> roots_;  // home first
};

}  // namespace rotviz
