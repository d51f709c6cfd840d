#include "app/animation/figure_progress.hpp"

#include "app/process/interrupt_signals.hpp"

#include <cstdio>

namespace rotviz {

FigureProgress ProgressReport::callbacks() {
  FigureProgress p;
  p.started = [this](int total) { progress_.emplace(total, quiet_); };
  p.frame_done = [this] {
    if (progress_) progress_->frame_done();
  };
  if (!quiet_) {
    p.note = [](const std::string& line) { std::fprintf(stderr, "rotviz: %s\n", line.c_str()); };
  }
  return p;
}

void ProgressReport::end() {
  if (progress_) progress_->end();
}

void ProgressReport::summary(int frames, const std::string& out) {
  if (progress_) progress_->summary(frames, out);
}

int report_stopped(const Stopped& s, const std::string& out, bool video, ProgressReport& report) {
  report.end();
  const char* name = signal_name(s.signal);
  if (s.before_first) {
    std::fprintf(stderr, "rotviz: stopped by %s before the first frame; nothing was written\n",
                 name);
  } else if (video) {
    const std::string of_pass =
        s.passes > 1 ? " of pass " + std::to_string(s.pass) + " of " + std::to_string(s.passes)
                     : "";
    std::fprintf(stderr, "rotviz: stopped by %s after %d of %d frames%s; %s was not written\n",
                 name, s.done, s.total, of_pass.c_str(), out.c_str());
  } else {
    std::fprintf(stderr,
                 "rotviz: stopped by %s after %d of %d frames; the frames in %s are complete "
                 "(--resume renders the rest)\n",
                 name, s.done, s.total, out.c_str());
  }
  return interrupted_status(s.signal);
}

}  // namespace rotviz
