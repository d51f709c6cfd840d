#pragma once
// A video file encoded by Debian's ffmpeg, fed raw RGBA frames on a pipe (no intermediate
// files). ffmpeg writes to a temporary name beside the target, renamed into place by commit():
// the target is either the complete video or untouched.
#include "output/atomic_file.hpp"
#include "output/child_process.hpp"
#include "output/frame_sink.hpp"

#include <string>
#include <vector>

namespace rotviz {

enum class VideoFormat {
  mp4,   // H.264 (libx264), yuv420p, BT.709; width and height must be even
  gif,   // one palette for the whole animation (palettegen, then paletteuse)
  webm,  // VP9 (libvpx-vp9) with alpha, yuva420p: transparent overlays
};

/// "mp4", "gif", "webm".
const char* video_format_name(VideoFormat format);

struct VideoSpec {
  VideoFormat format = VideoFormat::mp4;
  int width = 0;
  int height = 0;
  double fps = 30.0;
};

/// ffmpeg's command line for `spec`, reading raw RGBA from stdin and writing the file `output`.
std::vector<std::string> ffmpeg_arguments(const VideoSpec& spec, const std::string& output);

class VideoWriter : public FrameSink {
 public:
  /// Starts ffmpeg writing a temporary file in `path`'s directory. Throws OutputError: ffmpeg
  /// not installed (naming Debian's package), or the directory not writable.
  VideoWriter(std::string path, const VideoSpec& spec);
  /// Without commit(): kills ffmpeg and removes the temporary file.
  ~VideoWriter() override;
  /// Frames must come in order, one after another, each spec.width × spec.height.
  void write(const Image& image, int index) override;
  bool concurrent() const override { return false; }
  /// Ends the input, waits for ffmpeg to finish the file and renames it to `path`. Throws
  /// OutputError with ffmpeg's own last error line (e.g. "No space left on device").
  void commit() override;

 private:
  [[noreturn]] void fail_with_ffmpeg_error(const std::string& when);

  TemporaryFile temp_;  // declared before ffmpeg_: destroyed after ffmpeg is gone
  VideoSpec spec_;
  ChildProcess ffmpeg_;
  int next_index_ = -1;  // the frame write() expects next, once the first has come
};

}  // namespace rotviz
