#pragma once
// How the figure layer's jobs show on stderr: a FigureProgress that drives a Progress line (made
// when the job starts rendering, so its rate counts the frames alone), its notes as
// "rotviz: ..." lines, and the one line a stopped job leaves.
#include "app/animation/progress.hpp"
#include "figure/figure.hpp"

#include <optional>
#include <string>

namespace rotviz {

class ProgressReport {
 public:
  explicit ProgressReport(bool quiet) : quiet_(quiet) {}

  /// The callbacks to hand to the figure layer; this object must outlive the job.
  FigureProgress callbacks();
  /// Clears a terminal line still shown (before an error or the stop line).
  void end();
  /// "rotviz: wrote N frames to OUT ..." unless quiet; nothing if the job never started.
  void summary(int frames, const std::string& out);

 private:
  bool quiet_;
  std::optional<Progress> progress_;
};

/// Prints the line of a job of several frames that stopped (what stayed written of `out`, a
/// `video` or a PNG sequence) and returns the exit status interrupted_status(signal).
int report_stopped(const Stopped& stopped, const std::string& out, bool video,
                   ProgressReport& report);

}  // namespace rotviz
