// write_sequence (figure.hpp): an animation's frames rendered one after another while a worker
// thread hands the previous one to the sink (a PNG sequence in a directory, or a video through
// ffmpeg), with --resume and a clean stop at a stop request.
#include "figure/figure.hpp"
#include "figure/figure_record.hpp"
#include "figure/output_directory.hpp"
#include "figure/supersample.hpp"
#include "figure/usage_error.hpp"
#include "output/atomic_file.hpp"
#include "output/frame_writer.hpp"
#include "output/png_sequence.hpp"
#include "output/video_writer.hpp"
#include "scene/evaluate.hpp"
#include "scene/user_text.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

// The renderer's options of the sequence's frames: a WebM always has alpha (for overlays).
RenderOptions sequence_options(const Figure& figure, const Sequence& sequence) {
  RenderOptions options;
  options.width = figure.size.width;
  options.height = figure.size.height;
  options.transparent = figure.transparent || sequence.video == VideoFormat::webm;
  return options;
}

// Checks the output and creates its directory; throws before anything is rendered.
void prepare_output(const Sequence& sequence, const RenderOptions& options) {
  const fs::path& out = sequence.out;
  if (sequence.video) {
    check_video_options(*sequence.video, options.width, options.height, options.transparent,
                        sequence.fps);
    if (sequence.resume) {
      throw UsageError(
          "--resume: a video cannot be resumed (its frames are not separate files); render a PNG "
          "sequence (--frames into a directory) or shards, as docs/animations.md shows");
    }
    prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
    if (fs::is_directory(out)) {
      throw UsageError("-o " + out.string() + ": is a directory, not a video file");
    }
  } else {
    if (out.extension() == ".png") {
      throw UsageError("-o " + out.string() +
                       ": --frames writes a directory of frame_NNNNN.png files, not "
                       "one .png");
    }
    prepare_directory(out);
  }
}

// --resume: the temporaries a killed run left beside the frames of this range
// (.frame_N.png.XXXXXX), and no other file: another shard may be writing other frames there.
void remove_stale_frames(const Sequence& sequence, const FigureProgress& progress) {
  std::vector<std::string> names;
  for (int f = sequence.range.begin; f < sequence.range.end; ++f) {
    names.push_back(fs::path(sequence_frame_path(sequence.out, f)).filename().string());
  }
  const int removed = remove_stale_temporaries(Directory::open(sequence.out), names);
  if (removed > 0 && progress.note) {
    progress.note("removed " + std::to_string(removed) + " temporar" +
                  (removed == 1 ? "y" : "ies") + " an interrupted run left in " +
                  scene::printable_text(sequence.out.string()));
  }
}

// The frames of the range still to render: all of them, or with --resume those without a
// complete PNG of the right size.
std::vector<int> frames_to_render(const Sequence& sequence, const RenderOptions& options,
                                  const FigureProgress& progress) {
  if (sequence.resume) remove_stale_frames(sequence, progress);
  std::vector<int> frames;
  for (int f = sequence.range.begin; f < sequence.range.end; ++f) {
    if (sequence.resume &&
        is_complete_frame(sequence_frame_path(sequence.out, f), options.width, options.height)) {
      continue;
    }
    frames.push_back(f);
  }
  return frames;
}

std::unique_ptr<FrameSink> make_sink(const Figure& figure, const Sequence& sequence,
                                     const RenderOptions& options) {
  if (!sequence.video) {
    // Each PNG frame records what made it, as a single figure does: --from-png renders it again.
    return std::make_unique<PngSequence>(sequence.out.string(), [&figure](int frame) {
      return figure_png_options(figure, frame, "");
    });
  }
  VideoSpec spec;
  spec.format = *sequence.video;
  spec.width = options.width;
  spec.height = options.height;
  spec.fps = sequence.fps;
  return std::make_unique<VideoWriter>(sequence.out.string(), spec);
}

}  // namespace

Outcome write_sequence(const Figure& figure, const Sequence& sequence, const scene::StopCheck& stop,
                       const FigureProgress& progress) {
  // --- What to render, checked before the first pixel ---------------------------------------
  const RenderOptions options = sequence_options(figure, sequence);
  check_supersample(figure.size, figure.supersample);
  prepare_output(sequence, options);
  const std::vector<int> frames = frames_to_render(sequence, options, progress);
  const int total = sequence.range.end - sequence.range.begin;
  const std::string out = sequence.out.string();
  if (frames.empty()) {
    if (progress.note) {
      progress.note(
          "all " + std::to_string(total) + " frames of " + std::to_string(sequence.range.begin) +
          ":" + std::to_string(sequence.range.end) + " are complete in " + out + "; nothing to do");
    }
    return {};
  }
  const int count = static_cast<int>(frames.size());
  if (progress.note && count < total) {
    progress.note(std::to_string(total - count) + " of " + std::to_string(total) +
                  " frames are complete in " + out + "; rendering the other " +
                  std::to_string(count));
  }
  const auto stop_signal = [&stop] { return stop ? stop() : 0; };
  // Every frame's scene is evaluated first, so a bad value cannot stop a sequence half-way (for
  // 100000 frames that takes seconds: a stop request is honoured here too). The scenes are not
  // kept but evaluated again as they are rendered: kMaxFrames of them would not fit in memory.
  for (int f : frames) {
    int signal = stop_signal();
    try {
      if (signal == 0) scene::evaluate(figure.scene, figure.values, f, stop);
    } catch (const scene::EvaluationStopped& e) {
      signal = e.signal();
    }
    if (signal != 0) return {0, Stopped{signal, 0, count, 0, 1, true}};
  }

  // --- Render frame n+1 while a worker hands frame n to the sink ----------------------------
  // The sink first (a missing ffmpeg is reported before the renderer starts), the writer after
  // it: the writer drains into the sink before the sink is destroyed. A sink of several passes
  // (a GIF) takes every frame each pass: they are rendered again, to the same pixels.
  const std::unique_ptr<FrameSink> sink = make_sink(figure, sequence, options);
  const int passes = sink->passes();
  if (progress.started) progress.started(count * passes);
  FigureContext gl;
  SupersampledRenderer renderer(gl.renderer, options, figure.supersample);
  FrameWriter writer(*sink, 1, 4);
  std::size_t done = 0;  // frames of the current pass
  int pass = 0;
  for (; pass < passes && stop_signal() == 0; ++pass) {
    if (pass > 0) sink->next_pass();
    for (done = 0; done < frames.size() && stop_signal() == 0; ++done) {
      scene::Scene frame;
      try {
        frame = scene::evaluate(figure.scene, figure.values, frames[done], stop);
      } catch (const scene::EvaluationStopped&) {
        break;  // the stop request holds: the loops end and report it below
      }
      Image image = writer.take_buffer();
      renderer.render(frame, image);
      writer.submit(std::move(image), frames[done]);
      if (progress.frame_done) progress.frame_done();
    }
    writer.finish();  // the queued frames are complete: a PNG sequence keeps them
  }

  // --- Stopped: complete files only ---------------------------------------------------------
  if (const int signal = stop_signal(); signal != 0 && (pass < passes || done < frames.size())) {
    // `pass` counts the pass that was running, from 1 (the loop stepped past it).
    return {count, Stopped{signal, static_cast<int>(done), count, pass, passes, false}};
  }  // the video sink, not committed, removes its file
  sink->commit();
  return {count, std::nullopt};
}

}  // namespace rotviz
