// The frame writer: every queued frame lands on disk intact; a worker's error reaches the caller.
#include "output/frame_writer.hpp"
#include "output/output_error.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace rotviz {
namespace {

using testing::TempDir;

Image numbered(int n) {
  Image img(16, 9);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    img.rgba[i] = static_cast<std::uint8_t>(n * 31 + i * 7);
  }
  return img;
}

std::string frame_path(const TempDir& dir, int n) {
  return dir / ("f" + std::to_string(n) + ".png");
}

TEST(FrameWriter, WritesEveryFrame) {
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    TempDir dir;
    const int count = 20;
    {
      FrameWriter writer(threads, 2, PngWriteOptions{});
      for (int n = 0; n < count; ++n) writer.submit(numbered(n), frame_path(dir, n));
      writer.finish();
    }
    EXPECT_EQ(dir.entries().size(), static_cast<std::size_t>(count));  // no temporaries left
    for (int n = 0; n < count; ++n) {
      const PngFile f = load_png(frame_path(dir, n));
      EXPECT_EQ(f.image.rgba, numbered(n).rgba) << "frame " << n;
    }
  }
}

TEST(FrameWriter, PassesTheOptions) {
  TempDir dir;
  PngWriteOptions options;
  options.text = {{"Software", "rotviz"}};
  FrameWriter writer(1, 1, options);
  writer.submit(numbered(1), frame_path(dir, 1));
  writer.finish();
  EXPECT_EQ(load_png(frame_path(dir, 1)).text, options.text);
}

TEST(FrameWriter, RecyclesBuffers) {
  TempDir dir;
  FrameWriter writer(1, 2, PngWriteOptions{});
  EXPECT_TRUE(writer.take_buffer().rgba.empty());  // nothing written yet
  writer.submit(numbered(0), frame_path(dir, 0));
  writer.finish();
  const Image reused = writer.take_buffer();
  EXPECT_EQ(reused.width, 16);
  EXPECT_EQ(reused.rgba.size(), 16u * 9u * 4u);
}

TEST(FrameWriter, DestructorWritesWhatWasQueued) {
  TempDir dir;
  {
    FrameWriter writer(2, 8, PngWriteOptions{});
    for (int n = 0; n < 6; ++n) writer.submit(numbered(n), frame_path(dir, n));
  }
  for (int n = 0; n < 6; ++n) EXPECT_EQ(load_png(frame_path(dir, n)).image.rgba, numbered(n).rgba);
}

TEST(FrameWriter, WorkerErrorReachesTheCaller) {
  TempDir dir;
  testing::write_bytes(dir / "plain", "x");
  const std::string bad = dir / "plain/f.png";  // under a regular file: cannot be created
  for (int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    FrameWriter writer(threads, 2, PngWriteOptions{});
    try {
      writer.submit(numbered(0), bad);
      for (int n = 1; n < 30; ++n) writer.submit(numbered(n), frame_path(dir, n));
      writer.finish();
      ADD_FAILURE() << "the failed frame was not reported";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
    // Once reported, the error stays: later calls rethrow it.
    EXPECT_THROW(writer.finish(), OutputError);
    EXPECT_THROW(writer.submit(numbered(99), frame_path(dir, 99)), OutputError);
  }
  EXPECT_FALSE(std::filesystem::exists(frame_path(dir, 99)));
}

}  // namespace
}  // namespace rotviz
