#pragma once
// `rotviz render --frames A:B`, or into a video: the frames of an animation rendered one after
// another while the previous frame is encoded (a PNG sequence in a directory, or a video through
// ffmpeg), with progress, --resume, and a clean stop on SIGINT/SIGTERM.
#include "app/commands/frame_range.hpp"
#include "app/process/interrupt_signals.hpp"
#include "app/commands/scene_arguments.hpp"
#include "output/png_sequence.hpp"
#include "output/video_writer.hpp"
#include "render/renderer.hpp"

#include <optional>
#include <string>

namespace rotviz {

struct SequenceJob {
  FrameRange range;
  RenderOptions options;
  std::string out;                   // the directory of a PNG sequence, or the video file
  std::optional<VideoFormat> video;  // nullopt: a PNG sequence
  double fps = 30;                   // of the video
  bool resume = false;               // skip the PNG frames already complete
  int supersample = 1;               // render K× larger, filter down
  PngSequence::OptionsOf png_options;  // of PNG frame N: resolution, the record of what made it
  bool quiet = false;
};

/// Checks the job (before anything is rendered), renders it and returns the exit status: 0, or
/// interrupted_status(signal) after a stop (the PNG frames written are complete; a video is not
/// written at all). Throws for bad options (UsageError) and output failures
/// (OutputError).
int render_sequence(const LoadedScene& scene, const SequenceJob& job, InterruptSignals& signals);

}  // namespace rotviz
