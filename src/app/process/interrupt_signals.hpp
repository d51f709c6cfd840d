#pragma once
// SIGINT and SIGTERM as a request to stop, polled between frames and, through stop_check(),
// inside a frame's evaluation, with no global state: while an InterruptSignals lives they are
// blocked and read from a signalfd, so a long render stops at a frame boundary or in the middle
// of an evaluation and cleans up (complete files only, no temporaries) instead of dying
// mid-write.
#include "scene/work_budget.hpp"

#include <csignal>

namespace rotviz {

class InterruptSignals {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread. Construct it before any other thread
  /// starts (threads inherit the mask; llvmpipe starts its own in Context), so that no thread
  /// takes the default action. Throws OutputError if the signalfd cannot be made.
  InterruptSignals();
  /// Restores the signal mask; a signal that came after the last received() is discarded
  /// (the work it would have stopped is done).
  ~InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  /// The first stop signal received so far (SIGINT or SIGTERM), or 0. Never blocks.
  int received();
  /// received() as the evaluation's StopCheck (scene::evaluate asks it every few milliseconds
  /// of work). The InterruptSignals must outlive the evaluation.
  scene::StopCheck stop_check() {
    return [this] { return received(); };
  }
  /// The signalfd, readable when a stop signal is pending: poll it beside other descriptors.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  int signal_ = 0;
  sigset_t old_mask_{};
};

/// The exit status after `signal`: 128 + its number (130 for SIGINT, 143 for SIGTERM), as a
/// shell reports a process killed by it.
inline int interrupted_status(int signal) {
  return 128 + signal;
}

/// "SIGINT", "SIGTERM".
const char* signal_name(int signal);

}  // namespace rotviz
