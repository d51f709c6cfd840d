#include "app/process/file_watch.hpp"
#include "figure/usage_error.hpp"
#include "output/output_error.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rotviz {
namespace {

// A write ends with close (IN_CLOSE_WRITE, touch too); a rename onto the name is IN_MOVED_TO.
// IN_CREATE alone is not a change: the writer has not written yet. IN_ATTRIB is not watched: an
// unlink or a rename over the file sends it for the old file, which would read as a second save.
constexpr std::uint32_t kWritten = IN_CLOSE_WRITE | IN_MOVED_TO;
constexpr std::uint32_t kRemoved = IN_DELETE | IN_MOVED_FROM;

}  // namespace

FileWatch::FileWatch(const std::string& path, const std::string& option) : path_(path) {
  const std::filesystem::path p(path);
  name_ = p.filename().string();
  const std::string directory = p.has_parent_path() ? p.parent_path().string() : ".";
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0 || inotify_add_watch(fd_, directory.c_str(), kWritten | kRemoved) < 0) {
    const int err = errno;
    if (fd_ >= 0) close(fd_);
    throw UsageError(option + " " + path + ": cannot watch its directory " + directory + " (" +
                     std::strerror(err) + ")");
  }
}

FileWatch::~FileWatch() {
  close(fd_);
}

FileChange FileWatch::drain() {
  // inotify returns whole events only; a buffer of 4 KiB holds at least one of any name.
  alignas(inotify_event) char buffer[4096];
  FileChange change = FileChange::none;
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
      at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      if (e->len == 0 || name_ != e->name) continue;
      if (e->mask & kWritten) change = FileChange::written;
      if ((e->mask & kRemoved) != 0) change = FileChange::removed;  // the last event wins
    }
  }
  return change;
}

FileChange FileWatch::wait(int timeout_ms, InterruptSignals* signals) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (signals != nullptr && signals->received() != 0) return FileChange::stopped;
    const FileChange pending = drain();
    if (pending != FileChange::none) return pending;
    // Events of other files in the directory wake the poll too: the deadline stays fixed.
    int left = -1;
    if (timeout_ms >= 0) {
      const auto ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
      left = static_cast<int>(std::max<std::int64_t>(0, ms.count()));
    }
    pollfd fds[2] = {{fd_, POLLIN, 0}, {signals ? signals->fd() : -1, POLLIN, 0}};
    const int ready = poll(fds, signals ? 2 : 1, left);
    if (ready == 0) return FileChange::none;
    if (ready < 0 && errno != EINTR) {
      throw OutputError(std::string("watching ") + path_ + ": poll: " + std::strerror(errno));
    }
  }
}

void check_watchable(const std::string& scene) {
  if (scene.empty()) throw UsageError("--watch needs a scene FILE.json to watch");
  std::error_code ec;
  if (std::filesystem::is_regular_file(scene, ec)) return;
  const bool json = scene.size() > 5 && scene.compare(scene.size() - 5, 5, ".json") == 0;
  throw UsageError("--watch " + scene + ": " +
                   (json ? "no such file (--watch follows a scene file that exists)"
                         : "not a scene file; --watch follows a FILE.json as it is "
                           "edited, a preset never changes"));
}

int watch_file(FileWatch& watch, InterruptSignals& signals, const std::function<void()>& update,
               const std::function<void()>& removed) {
  update();
  for (;;) {
    switch (watch.wait(-1, &signals)) {
      case FileChange::written:
        update();
        break;
      case FileChange::removed:
        removed();
        break;
      case FileChange::stopped:
        return signals.received();
      case FileChange::none:
        break;
    }
  }
}

}  // namespace rotviz
