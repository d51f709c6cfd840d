#pragma once
// The work budget of one frame's evaluation: a scene file is small, but its definitions may
// refer to each other many times over (d1 = ten copies of d0, d2 = ten of d1, ... d16: 10^16
// evaluations in 1 KB), so depth and size limits do not bound the time. The evaluation counts
// what it does — expression nodes evaluated through definitions, rotations composed and their
// expression nodes — and stops with one SceneError at kMaxFrameWork units. The same count asks
// a StopCheck now and then, so a stop request (SIGINT, SIGTERM) ends a long evaluation
// promptly, with no global state.
#include <cstddef>
#include <functional>

namespace rotviz::scene {

/// The signal number of a pending stop request (SIGINT, SIGTERM), or 0. Empty: never stop.
using StopCheck = std::function<int()>;

/// Thrown when a StopCheck asked to stop. Not a std::exception, so that no handler of errors
/// (`catch (const std::exception&)`) takes a stop for a failure: the scene was not wrong. The
/// caller exits with 128 + signal() after the unwinding has removed every temporary.
class EvaluationStopped {
 public:
  explicit EvaluationStopped(int signal) : signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Units of one frame's evaluation: expression nodes and rotations. The presets' peak is
/// stated in docs/hardening.md (work_budget_test checks it stays 100 times below); at the limit
/// the evaluation has taken about 0.13 s of CPU on the project's machine (25 ns a unit).
constexpr std::size_t kMaxFrameWork = 5000000;
/// A StopCheck is asked once this many units have been charged since the last time (a few
/// milliseconds of work; asking costs one read of a signalfd).
constexpr std::size_t kStopCheckUnits = 1u << 16;

/// a + b and a · b, stopping at the largest size_t instead of wrapping (work counted in advance,
/// such as samples · size of a rotation, may exceed 2^64 for a hostile scene).
std::size_t saturating_add(std::size_t a, std::size_t b);
std::size_t saturating_multiply(std::size_t a, std::size_t b);

class WorkBudget {
 public:
  explicit WorkBudget(StopCheck stop = {}, std::size_t limit = kMaxFrameWork)
      : stop_(std::move(stop)), limit_(limit) {}

  /// Counts `units` of work about to be done. Throws SceneError naming the limit when the
  /// total would exceed it, and EvaluationStopped when the StopCheck (asked every
  /// kStopCheckUnits units) reports a signal.
  void charge(std::size_t units);
  /// Asks the StopCheck now (between elements); throws EvaluationStopped.
  void check_stop();
  std::size_t used() const { return used_; }

 private:
  StopCheck stop_;
  std::size_t limit_;
  std::size_t used_ = 0;
  std::size_t since_check_ = 0;
};

}  // namespace rotviz::scene
