#include "output/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

extern char** environ;

namespace rotviz {
namespace {

// Blocks SIGPIPE in the calling thread for its lifetime. A write to a pipe whose reader has
// gone then fails with EPIPE instead of killing the process; the SIGPIPE it raised is
// consumed before the mask is restored (unless one was already pending), so that no other
// code sees it. The usual pattern for libraries that write pipes (as in git and libcurl).
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
  }
  ~SigpipeBlock() {
    if (raised_ && !was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) < 0 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;
  void raised() { raised_ = true; }

 private:
  sigset_t pipe_{};
  sigset_t old_{};
  bool was_pending_ = false;
  bool raised_ = false;
};

[[noreturn]] void fail(const std::string& program, const std::string& what, int err) {
  throw OutputError("cannot run " + program + ": " + what + ": " + std::strerror(err));
}

// posix_spawn's attribute and file-action objects, released on every path.
struct SpawnSetup {
  posix_spawnattr_t attr{};
  posix_spawn_file_actions_t actions{};
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, ChildOutput output) {
  const std::string& program = argv.at(0);
  int in[2];
  if (pipe2(in, O_CLOEXEC) != 0) fail(program, "pipe", errno);
  int out[2] = {-1, -1};
  if (output == ChildOutput::lines && pipe2(out, O_CLOEXEC) != 0) {
    const int err = errno;
    close(in[0]);
    close(in[1]);
    fail(program, "pipe", err);
  }
  stdout_fd_ = out[0];
  stdin_fd_ = in[1];
  // A larger pipe means fewer context switches per frame (a 1280x720 frame is 3.7 MB);
  // failure (a lower /proc/sys/fs/pipe-max-size) only costs speed.
  fcntl(stdin_fd_, F_SETPIPE_SZ, 1 << 20);
  stderr_fd_ = memfd_create("child-stderr", MFD_CLOEXEC);
  if (stderr_fd_ < 0) {
    const int err = errno;
    close(in[0]);
    close(stdin_fd_);
    if (out[0] >= 0) close(out[0]);
    if (out[1] >= 0) close(out[1]);
    fail(program, "memfd_create", err);
  }

  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, in[0], STDIN_FILENO);
  if (out[1] >= 0) {
    posix_spawn_file_actions_adddup2(&setup.actions, out[1], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_adddup2(&setup.actions, stderr_fd_, STDERR_FILENO);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&setup.attr, &none);
  posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  posix_spawnattr_setpgroup(&setup.attr, 0);
  posix_spawnattr_setflags(&setup.attr,
                           POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int err =
      posix_spawnp(&pid_, program.c_str(), &setup.actions, &setup.attr, args.data(), environ);
  close(in[0]);
  if (out[1] >= 0) close(out[1]);  // the child's end: EOF once the child has gone
  if (err != 0) {
    pid_ = -1;
    close(stdin_fd_);
    close(stderr_fd_);
    if (stdout_fd_ >= 0) close(stdout_fd_);
    if (err == ENOENT) throw ProgramNotFound(program + " not found on PATH");
    fail(program, "posix_spawnp", err);
  }
}

ChildProcess::~ChildProcess() {
  kill();
  close(stderr_fd_);
  if (stdout_fd_ >= 0) close(stdout_fd_);
}

bool ChildProcess::read_line(std::string& line) {
  while (true) {
    const std::size_t end = received_.find('\n');
    if (end != std::string::npos) {
      line = received_.substr(0, end);
      received_.erase(0, end + 1);
      return true;
    }
    if (stdout_fd_ < 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(stdout_fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    received_.append(buffer, static_cast<std::size_t>(n));
  }
}

bool ChildProcess::write_stdin(const void* data, std::size_t size) {
  SigpipeBlock block;
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      if (errno == EPIPE) block.raised();
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

int ChildProcess::close_and_wait() {
  if (stdin_fd_ >= 0) close(stdin_fd_);
  stdin_fd_ = -1;
  if (pid_ < 0) return -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void ChildProcess::kill() {
  if (pid_ >= 0) ::kill(pid_, SIGKILL);
  close_and_wait();
}

void ChildProcess::terminate() const {
  if (pid_ >= 0) ::kill(pid_, SIGTERM);
}

std::string ChildProcess::last_error_line() const {
  const off_t end = lseek(stderr_fd_, 0, SEEK_END);
  const off_t start = std::max<off_t>(0, end - 4096);
  std::string text(static_cast<std::size_t>(end - start), '\0');
  const ssize_t n = pread(stderr_fd_, text.data(), text.size(), start);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) {
    text.pop_back();
  }
  const std::size_t from = text.find_last_of("\r\n");
  std::string line = from == std::string::npos ? text : text.substr(from + 1);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

}  // namespace rotviz
