#pragma once
// A video file encoded by Debian's ffmpeg, fed raw RGBA frames on a pipe (no intermediate
// frame files). ffmpeg writes to a temporary name beside the target, renamed into place by
// commit(): the target is either the complete video or untouched. A GIF takes the frames twice,
// so that ffmpeg never holds them all (see video_passes).
#include "output/atomic_file.hpp"
#include "output/child_process.hpp"
#include "output/frame_sink.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rotviz {

enum class VideoFormat {
  mp4,   // H.264 (libx264), yuv420p, BT.709; width and height must be even
  gif,   // one palette for the whole animation (palettegen, then paletteuse: two passes)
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

/// How many passes over the frames `format` takes. A GIF's one palette depends on every frame,
/// and ffmpeg's palettegen gives it only at the end of its input: fed once (split into
/// palettegen and paletteuse), ffmpeg held every frame until then (8.6 GB for 2,000 frames at
/// 1280×720). So a GIF takes 2 passes: the first makes the palette, the second maps the frames
/// to it, each in the memory of a frame. The file is the one-pass command's, byte for byte.
/// Other formats: 1.
int video_passes(VideoFormat format);

/// ffmpeg's command line for pass `pass` (0 ≤ pass < video_passes) of `spec`, reading raw RGBA
/// from stdin. The last pass writes the video `output`; a GIF's first pass writes its palette
/// (a 16×16 PNG) to `palette`, which its second pass reads (`palette` is unused otherwise).
std::vector<std::string> ffmpeg_arguments(const VideoSpec& spec, int pass,
                                          const std::string& output, const std::string& palette);

class VideoWriter : public FrameSink {
 public:
  /// Starts ffmpeg's first pass writing a temporary file in `path`'s directory. Throws
  /// OutputError: ffmpeg not installed (naming Debian's package), or the directory not writable.
  VideoWriter(std::string path, const VideoSpec& spec);
  /// Without commit(): kills ffmpeg and removes the temporary files.
  ~VideoWriter() override;
  /// Frames must come in order, one after another, each spec.width × spec.height; each pass
  /// the same frames.
  void write(const Image& image, int index) override;
  bool concurrent() const override { return false; }
  int passes() const override { return video_passes(spec_.format); }
  /// Waits for the pass's ffmpeg to finish (a GIF's palette) and starts the next one. Throws
  /// OutputError with ffmpeg's own last error line.
  void next_pass() override;
  /// After the last pass: ends the input, waits for ffmpeg to finish the file and renames it to
  /// `path`. Throws OutputError with ffmpeg's own last error line (e.g. "No space left on
  /// device").
  void commit() override;

 private:
  void start_ffmpeg();
  [[noreturn]] void fail_with_ffmpeg_error(const std::string& when);

  // Declared before ffmpeg_: the files are removed after ffmpeg is gone.
  TemporaryFile temp_;
  std::optional<TemporaryFile> palette_;  // a GIF's palette between its passes
  VideoSpec spec_;
  int pass_ = 0;
  std::optional<ChildProcess> ffmpeg_;  // the current pass's
  int next_index_ = -1;  // the frame write() expects next, once the pass's first has come
};

}  // namespace rotviz
