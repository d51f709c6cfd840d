#pragma once
// A program run without a shell (posix_spawnp) with a pipe to its standard input, for encoders
// such as ffmpeg. Its stdout goes to /dev/null; its stderr is kept in an anonymous temporary
// file so that a failure can be reported in one line.
#include "output/output_error.hpp"

#include <sys/types.h>
#include <string>
#include <vector>

namespace rotviz {

class ChildProcess {
 public:
  /// Starts `argv[0]`, looked up on PATH, in its own process group (a Ctrl-C at the terminal
  /// reaches only rotviz, which decides what to do with the child), with default signal
  /// handling and nothing blocked. Throws ProgramNotFound if it is not on PATH, OutputError for
  /// any other failure to start.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();  // a child still running is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes all `size` bytes to the child's stdin. False if the child closed it or exited
  /// (EPIPE); SIGPIPE is never raised in this process.
  bool write_stdin(const void* data, std::size_t size);
  /// Closes stdin (end of input) and waits for the child: its exit status, or 128 + signal
  /// (-1 once it has been reaped).
  int close_and_wait();
  /// Kills the child (SIGKILL) and reaps it; nothing if it has already been reaped.
  void kill();
  /// The last non-empty line the child wrote to stderr, at most 300 bytes.
  std::string last_error_line() const;

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
};

/// The program is not installed (not found on PATH).
class ProgramNotFound : public OutputError {
 public:
  using OutputError::OutputError;
};

}  // namespace rotviz
