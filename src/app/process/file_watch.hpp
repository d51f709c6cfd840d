#pragma once
// Changes to one file on disk, for `--watch`: inotify on the file's directory, not on the file,
// so that every way an editor saves works — writing in place, writing a temporary file and
// renaming it over the name, deleting the file and creating it again. Reads of the events never
// block; wait() sleeps on the inotify descriptor and, when given, the stop signals' descriptor
// together, so a watch loop needs no thread and no timer.
#include "app/process/interrupt_signals.hpp"

#include <functional>
#include <string>

namespace rotviz {

/// What a wait saw. `written`: the file was closed after writing (touch too) or created by a
/// rename onto its name; `removed`: it was deleted or renamed away and
/// not written since; `stopped`: SIGINT or SIGTERM; `none`: the time ran out.
enum class FileChange { none, written, removed, stopped };

class FileWatch {
 public:
  /// Watches `path`. Throws UsageError naming the option when its directory cannot
  /// be watched (it does not exist, is unreadable, or inotify's limits are reached).
  FileWatch(const std::string& path, const std::string& option);
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  const std::string& path() const { return path_; }

  /// Waits up to `timeout_ms` (< 0: without end; 0: only what is pending) for a change of the
  /// file or, when `signals` is given, for a stop signal. The events pending when it returns
  /// are all read: several saves in a row are one change.
  FileChange wait(int timeout_ms, InterruptSignals* signals = nullptr);

 private:
  FileChange drain();
  std::string path_;
  std::string name_;  // the file's name in its directory
  int fd_ = -1;
};

/// Checks the scene argument of --watch: an existing scene file, not a preset's name. Throws
/// UsageError saying which.
void check_watchable(const std::string& scene);

/// The watch loop of `render --watch`: calls `update` once, then after every write of the file
/// until SIGINT or SIGTERM, and `removed` when the file goes away (it may come back). Returns
/// the signal that ended it.
int watch_file(FileWatch& watch, InterruptSignals& signals, const std::function<void()>& update,
               const std::function<void()>& removed);

}  // namespace rotviz
