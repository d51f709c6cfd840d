// Progress lines: the status text, plain lines every 10% or 5 s, the terminal line redrawn at
// most every 0.1 s and cleared at the end, nothing when quiet.
#include "app/animation/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rotviz {
namespace {

using Clock = Progress::Clock;

// Runs `frames` frames of `seconds_each` through a Progress writing into memory.
std::string run(int total, int frames, double seconds_each, bool terminal, bool quiet = false) {
  char* buffer = nullptr;
  std::size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  const Clock::time_point start{};
  {
    Progress p(total, quiet, terminal, out, start);
    for (int i = 1; i <= frames; ++i) {
      p.frame_done(start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(i * seconds_each)));
    }
    p.end();
  }
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(Progress, Status) {
  EXPECT_EQ(Progress::status(30, 120, 1.0), "frame 30/120 · 30.0 frames/s · ETA 3 s");
  EXPECT_EQ(Progress::status(37, 120, 37 / 41.2), "frame 37/120 · 41.2 frames/s · ETA 3 s");
  EXPECT_EQ(Progress::status(10, 1000, 1.0), "frame 10/1000 · 10.0 frames/s · ETA 1 min 39 s");
  EXPECT_EQ(Progress::status(120, 120, 2.0), "frame 120/120 · 60.0 frames/s · ETA 0 s");
  EXPECT_EQ(Progress::status(0, 120, 0.0), "frame 0/120");
}

TEST(Progress, PlainLinesEveryTenthOfTheFrames) {
  // 100 fast frames: frames 10, 20, ..., 90; the 100th is left to the summary line.
  const std::string text = run(100, 100, 0.01, false);
  EXPECT_EQ(count(text, "\n"), 9) << text;
  EXPECT_EQ(text.rfind("rotviz: frame 10/100 · 100.0 frames/s", 0), 0u) << text;
  EXPECT_NE(text.find("rotviz: frame 90/100"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(Progress, PlainLinesAtLeastEveryFiveSeconds) {
  // 1000 frames of 1 s: a tenth would be 100 s, so a line every 5 frames instead.
  const std::string text = run(1000, 20, 1.0, false);
  EXPECT_EQ(count(text, "\n"), 4) << text;
  EXPECT_NE(text.find("frame 5/1000"), std::string::npos) << text;
  EXPECT_NE(text.find("frame 20/1000"), std::string::npos) << text;
}

TEST(Progress, TerminalLineRedrawnInPlace) {
  // 100 frames of 10 ms on a terminal: a redraw every 0.1 s (every 10 frames), the last frame
  // always, then the line cleared.
  const std::string text = run(100, 100, 0.01, true);
  EXPECT_EQ(count(text, "\n"), 0) << text;
  EXPECT_GE(count(text, "\rframe "), 9) << text;
  EXPECT_LE(count(text, "\rframe "), 11) << text;
  EXPECT_NE(text.find("\rframe 100/100 · 100.0 frames/s · ETA 0 s\033[K"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K");
}

TEST(Progress, QuietPrintsNothing) {
  EXPECT_EQ(run(100, 100, 0.01, false, true), "");
  EXPECT_EQ(run(100, 100, 0.01, true, true), "");
}

}  // namespace
}  // namespace rotviz
