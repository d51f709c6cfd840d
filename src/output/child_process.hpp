#pragma once
// A program run without a shell (posix_spawnp) with a pipe to its standard input, for encoders
// such as ffmpeg and rotviz's own test workers. Its stdout goes to /dev/null or, when asked, to a
// pipe read line by line; its stderr is kept in an anonymous temporary file so that a failure
// can be reported in one line.
#include "output/output_error.hpp"

#include <sys/types.h>
#include <string>
#include <vector>

namespace rotviz {

/// Where the child's standard output goes.
enum class ChildOutput { discard, lines };

class ChildProcess {
 public:
  /// Starts `argv[0]`, looked up on PATH, in its own process group (a Ctrl-C at the terminal
  /// reaches only rotviz, which decides what to do with the child), with default signal
  /// handling and nothing blocked. Throws ProgramNotFound if it is not on PATH, OutputError for
  /// any other failure to start.
  explicit ChildProcess(const std::vector<std::string>& argv,
                        ChildOutput output = ChildOutput::discard);
  ~ChildProcess();  // a child still running is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Writes all `size` bytes to the child's stdin. False if the child closed it or exited
  /// (EPIPE); SIGPIPE is never raised in this process.
  bool write_stdin(const void* data, std::size_t size);
  /// With ChildOutput::lines: the next line the child wrote to stdout, without its '\n'. False
  /// at the end of its output (it exited or closed stdout) before a complete line.
  bool read_line(std::string& line);
  /// Closes stdin (end of input) and waits for the child: its exit status, or 128 + signal
  /// (-1 once it has been reaped).
  int close_and_wait();
  /// Kills the child (SIGKILL) and reaps it; nothing if it has already been reaped.
  void kill();
  /// Asks the child to stop: SIGTERM to it (it is still reaped by close_and_wait or kill). Safe
  /// beside a read_line in another thread as long as neither reaps it meanwhile.
  void terminate() const;
  /// The last non-empty line the child wrote to stderr, at most 300 bytes.
  std::string last_error_line() const;

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
  int stdout_fd_ = -1;    // ChildOutput::lines only
  std::string received_;  // read from stdout, not yet returned by read_line
};

/// The program is not installed (not found on PATH).
class ProgramNotFound : public OutputError {
 public:
  using OutputError::OutputError;
};

}  // namespace rotviz
