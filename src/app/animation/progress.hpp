#pragma once
// Progress of a sequence on stderr: frames done of total, frames/s, ETA. On a terminal one line
// rewritten in place ("\r"); otherwise (a log file, a batch job) a plain line every 10% of the
// frames or every 5 s, whichever comes first. Silent when quiet.
#include <chrono>
#include <cstdio>
#include <string>

namespace rotviz {

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  /// `total` ≥ 1 frames; `terminal`: whether `out` is a terminal (isatty).
  Progress(int total, bool quiet, bool terminal, std::FILE* out, Clock::time_point start);
  /// For stderr, now.
  Progress(int total, bool quiet);
  /// Clears a terminal line still shown, so that an error printed next starts on a clean line.
  ~Progress() { end(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One more frame done at `now`.
  void frame_done(Clock::time_point now = Clock::now());
  /// Clears the terminal line, so that the summary or an error takes its place.
  void end();
  /// Unless quiet: "rotviz: wrote N frames to OUT in S s (R frames/s)", timed from the start.
  void summary(int frames, const std::string& out, Clock::time_point now = Clock::now());

  /// "frame 37/120 · 41.2 frames/s · ETA 2 s" after `done` frames in `seconds` (the ETA
  /// assumes the rate so far; "ETA 2 min 05 s" from a minute on).
  static std::string status(int done, int total, double seconds);

 private:
  int total_;
  bool quiet_;
  bool terminal_;
  std::FILE* out_;
  Clock::time_point start_;
  Clock::time_point last_print_;
  int done_ = 0;
  int last_printed_done_ = 0;
  bool line_open_ = false;  // a terminal line is waiting for end()
};

}  // namespace rotviz
