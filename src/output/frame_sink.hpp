#pragma once
// Where the frames of an animation go: a PNG sequence or a video. FrameWriter feeds a sink from
// its worker threads while the caller renders the next frame.
#include "image/image.hpp"

namespace rotviz {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Writes frame `index` (the scene's absolute frame number). Throws OutputError. Called
  /// concurrently and out of order only if concurrent() is true.
  virtual void write(const Image& image, int index) = 0;
  /// Whether write() may run on several threads at once, in any order.
  virtual bool concurrent() const = 0;
  /// How many times the sink takes every frame, in the same order: more than once for a sink
  /// that streams in bounded memory what it could only write after seeing all frames (a GIF's
  /// one palette). The frames must be the same each pass (rendering is deterministic).
  virtual int passes() const { return 1; }
  /// Between passes, after the pass's last write(): ends that pass. Throws OutputError.
  virtual void next_pass() {}
  /// After the last frame: completes the output (a video is finalized and renamed into
  /// place). A sink destroyed without commit() leaves no partial output behind.
  virtual void commit() = 0;
};

}  // namespace rotviz
