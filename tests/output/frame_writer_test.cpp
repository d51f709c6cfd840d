// The frame writer: every queued frame reaches its sink intact (a PNG sequence on disk); a
// worker's error reaches the caller.
#include "output/frame_writer.hpp"
#include "output/output_error.hpp"
#include "output/png_sequence.hpp"
#include "output/temp_dir.hpp"

#include <gtest/gtest.h>

#include <atomic>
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
  return sequence_frame_path(dir.path().string(), n);
}

// Fails at one frame index, counts the others.
class FailingSink : public FrameSink {
 public:
  explicit FailingSink(int bad) : bad_(bad) {}
  void write(const Image&, int index) override {
    if (index == bad_) throw OutputError("cannot write frame " + std::to_string(index));
    ++written;
  }
  bool concurrent() const override { return true; }
  void commit() override {}
  std::atomic<int> written{0};

 private:
  int bad_;
};

TEST(FrameWriter, WritesEveryFrame) {
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    TempDir dir;
    const int count = 20;
    {
      PngSequence sink(dir.path().string(), [](int) { return PngWriteOptions{}; });
      FrameWriter writer(sink, threads, 2);
      for (int n = 0; n < count; ++n) writer.submit(numbered(n), n);
      writer.finish();
    }
    EXPECT_EQ(dir.entries().size(), static_cast<std::size_t>(count));  // no temporaries left
    for (int n = 0; n < count; ++n) {
      const PngFile f = load_png(frame_path(dir, n));
      EXPECT_EQ(f.image.rgba, numbered(n).rgba) << "frame " << n;
    }
  }
}

// Each frame gets the options made for its own index.
TEST(FrameWriter, PassesEachFramesOptions) {
  TempDir dir;
  auto options_of = [](int index) {
    PngWriteOptions options;
    options.text = {{"Software", "rotviz"}, {"frame", std::to_string(index)}};
    return options;
  };
  PngSequence sink(dir.path().string(), options_of);
  FrameWriter writer(sink, 2, 2);
  for (int n : {1, 2, 5}) writer.submit(numbered(n), n);
  writer.finish();
  for (int n : {1, 2, 5}) EXPECT_EQ(load_png(frame_path(dir, n)).text, options_of(n).text);
}

TEST(FrameWriter, RecyclesBuffers) {
  TempDir dir;
  PngSequence sink(dir.path().string(), [](int) { return PngWriteOptions{}; });
  FrameWriter writer(sink, 1, 2);
  EXPECT_TRUE(writer.take_buffer().rgba.empty());  // nothing written yet
  writer.submit(numbered(0), 0);
  writer.finish();
  const Image reused = writer.take_buffer();
  EXPECT_EQ(reused.width, 16);
  EXPECT_EQ(reused.rgba.size(), 16u * 9u * 4u);
}

TEST(FrameWriter, DestructorWritesWhatWasQueued) {
  TempDir dir;
  {
    PngSequence sink(dir.path().string(), [](int) { return PngWriteOptions{}; });
    FrameWriter writer(sink, 2, 8);
    for (int n = 0; n < 6; ++n) writer.submit(numbered(n), n);
  }
  for (int n = 0; n < 6; ++n) EXPECT_EQ(load_png(frame_path(dir, n)).image.rgba, numbered(n).rgba);
}

TEST(FrameWriter, WorkerErrorReachesTheCaller) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    FailingSink sink(0);
    FrameWriter writer(sink, threads, 2);
    try {
      for (int n = 0; n < 30; ++n) writer.submit(numbered(n), n);
      writer.finish();
      ADD_FAILURE() << "the failed frame was not reported";
    } catch (const OutputError& e) {
      EXPECT_STREQ(e.what(), "cannot write frame 0");
    }
    // Once reported, the error stays: later calls rethrow it.
    EXPECT_THROW(writer.finish(), OutputError);
    EXPECT_THROW(writer.submit(numbered(99), 99), OutputError);
    // With one worker the frames after the failed one are dropped, not written.
    if (threads == 1) {
      EXPECT_EQ(sink.written, 0);
    }
  }
}

TEST(PngSequence, NamesFramesByAbsoluteIndex) {
  EXPECT_EQ(sequence_frame_path("out", 7), "out/frame_00007.png");
  EXPECT_EQ(sequence_frame_path("a/b", 123456), "a/b/frame_123456.png");
}

TEST(PngSequence, CompleteFramesAreDecodableAndOfTheRightSize) {
  TempDir dir;
  const std::string good = dir / "good.png";
  save_png(good, numbered(3));
  EXPECT_TRUE(is_complete_frame(good, 16, 9));
  EXPECT_FALSE(is_complete_frame(good, 16, 10));  // another size
  EXPECT_FALSE(is_complete_frame(dir / "missing.png", 16, 9));
  const std::string bytes = testing::read_bytes(good);
  testing::write_bytes(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(is_complete_frame(dir / "cut.png", 16, 9));  // truncated
  std::filesystem::create_directory(dir / "dir.png");
  EXPECT_FALSE(is_complete_frame(dir / "dir.png", 16, 9));
}

}  // namespace
}  // namespace rotviz
