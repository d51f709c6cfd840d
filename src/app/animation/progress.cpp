#include "app/animation/progress.hpp"

#include <unistd.h>
#include <cmath>

namespace rotviz {
namespace {

constexpr double kTerminalInterval = 0.1;  // s between redraws of the terminal line
constexpr double kPlainInterval = 5.0;     // s between plain lines at most
constexpr double kPlainFraction = 0.1;     // of the frames between plain lines at most

double seconds_between(Progress::Clock::time_point a, Progress::Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

Progress::Progress(int total, bool quiet, bool terminal, std::FILE* out, Clock::time_point start)
    : total_(total),
      quiet_(quiet),
      terminal_(terminal),
      out_(out),
      start_(start),
      last_print_(start) {}

Progress::Progress(int total, bool quiet)
    : Progress(total, quiet, isatty(fileno(stderr)) == 1, stderr, Clock::now()) {}

std::string Progress::status(int done, int total, double seconds) {
  char text[128];
  const double rate = seconds > 0 ? done / seconds : 0;
  if (rate > 0) {
    const long eta = std::lround(std::ceil((total - done) / rate));
    char left[32];
    if (eta < 60) {
      std::snprintf(left, sizeof left, "%ld s", eta);
    } else {
      std::snprintf(left, sizeof left, "%ld min %02ld s", eta / 60, eta % 60);
    }
    std::snprintf(text, sizeof text, "frame %d/%d · %.1f frames/s · ETA %s", done, total, rate,
                  left);
  } else {
    std::snprintf(text, sizeof text, "frame %d/%d", done, total);
  }
  return text;
}

void Progress::frame_done(Clock::time_point now) {
  ++done_;
  if (quiet_) return;
  const double since_print = seconds_between(last_print_, now);
  const std::string line = status(done_, total_, seconds_between(start_, now));
  if (terminal_) {
    if (since_print < kTerminalInterval && done_ < total_) return;
    std::fprintf(out_, "\r%s\033[K", line.c_str());  // \033[K: erase the rest of a longer line
    line_open_ = true;
  } else {
    const bool fraction = done_ - last_printed_done_ >= std::ceil(kPlainFraction * total_);
    if (!fraction && since_print < kPlainInterval) return;
    if (done_ == total_) return;  // the summary line says it
    std::fprintf(out_, "rotviz: %s\n", line.c_str());
    last_printed_done_ = done_;
  }
  std::fflush(out_);
  last_print_ = now;
}

void Progress::end() {
  if (!line_open_) return;
  std::fputs("\r\033[K", out_);  // the summary line takes the progress line's place
  std::fflush(out_);
  line_open_ = false;
}

void Progress::summary(int frames, const std::string& out, Clock::time_point now) {
  end();
  if (quiet_) return;
  const double seconds = seconds_between(start_, now);
  std::fprintf(out_, "rotviz: wrote %d frame%s to %s in %.2f s (%.1f frames/s)\n", frames,
               frames == 1 ? "" : "s", out.c_str(), seconds, frames / seconds);
}

}  // namespace rotviz
