#include "scene/work_budget.hpp"

#include "scene/scene_error.hpp"

#include <limits>
#include <string>

namespace rotviz::scene {

std::size_t saturating_add(std::size_t a, std::size_t b) {
  const std::size_t most = std::numeric_limits<std::size_t>::max();
  return a > most - b ? most : a + b;
}

std::size_t saturating_multiply(std::size_t a, std::size_t b) {
  const std::size_t most = std::numeric_limits<std::size_t>::max();
  return b != 0 && a > most / b ? most : a * b;
}

void WorkBudget::charge(std::size_t units) {
  used_ = saturating_add(used_, units);
  if (used_ > limit_) {
    throw SceneError("the evaluation of one frame would exceed the work budget of " +
                     std::to_string(limit_) +
                     " units (expression nodes evaluated and rotations composed, counting "
                     "every use of a definition; see docs/hardening.md)");
  }
  since_check_ += units;
  if (since_check_ >= kStopCheckUnits) check_stop();
}

void WorkBudget::check_stop() {
  since_check_ = 0;
  if (stop_) {
    if (const int signal = stop_(); signal != 0) throw EvaluationStopped(signal);
  }
}

}  // namespace rotviz::scene
