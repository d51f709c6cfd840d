#include "app/animation/render_sequence.hpp"

#include "app/animation/output_format.hpp"
#include "app/animation/progress.hpp"
#include "app/animation/supersample.hpp"
#include "app/commands/output_directory.hpp"
#include "app/usage_error.hpp"
#include "output/atomic_file.hpp"
#include "output/frame_writer.hpp"
#include "output/png_sequence.hpp"
#include "render/context.hpp"
#include "scene/evaluate.hpp"
#include "scene/user_text.hpp"

#include <cassert>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotviz {
namespace {

namespace fs = std::filesystem;

// Checks the output and creates its directory; throws before anything is rendered.
void prepare_output(const SequenceJob& job) {
  const fs::path out(job.out);
  if (job.video) {
    check_video_options(*job.video, job.options.width, job.options.height, job.options.transparent,
                        job.fps);
    if (job.resume) {
      throw UsageError(
          "--resume: a video cannot be resumed (its frames are not separate files); render a PNG "
          "sequence (--frames into a directory) or shards, as docs/animations.md shows");
    }
    prepare_directory(out.has_parent_path() ? out.parent_path() : fs::path("."));
    if (fs::is_directory(out)) {
      throw UsageError("-o " + job.out + ": is a directory, not a video file");
    }
  } else {
    if (out.extension() == ".png") {
      throw UsageError("-o " + job.out +
                       ": --frames writes a directory of frame_NNNNN.png files, not one .png");
    }
    prepare_directory(out);
  }
}

// --resume: the temporaries a killed run left beside the frames of this range
// (.frame_N.png.XXXXXX), and no other file: another shard may be writing other frames there.
void remove_stale_frames(const SequenceJob& job) {
  std::vector<std::string> names;
  for (int f = job.range.begin; f < job.range.end; ++f) {
    names.push_back(fs::path(sequence_frame_path(job.out, f)).filename().string());
  }
  const int removed = remove_stale_temporaries(Directory::open(job.out), names);
  if (removed > 0 && !job.quiet) {
    std::fprintf(stderr, "rotviz: removed %d temporar%s an interrupted run left in %s\n", removed,
                 removed == 1 ? "y" : "ies", scene::printable_text(job.out).c_str());
  }
}

// The frames of the range still to render: all of them, or with --resume those without a
// complete PNG of the right size.
std::vector<int> frames_to_render(const SequenceJob& job) {
  if (job.resume) remove_stale_frames(job);
  std::vector<int> frames;
  for (int f = job.range.begin; f < job.range.end; ++f) {
    if (job.resume &&
        is_complete_frame(sequence_frame_path(job.out, f), job.options.width, job.options.height)) {
      continue;
    }
    frames.push_back(f);
  }
  return frames;
}

std::unique_ptr<FrameSink> make_sink(const SequenceJob& job) {
  if (!job.video) {
    assert(job.png_options && "a PNG sequence needs SequenceJob::png_options");
    return std::make_unique<PngSequence>(job.out, job.png_options);
  }
  VideoSpec spec;
  spec.format = *job.video;
  spec.width = job.options.width;
  spec.height = job.options.height;
  spec.fps = job.fps;
  return std::make_unique<VideoWriter>(job.out, spec);
}

}  // namespace

int render_sequence(const LoadedScene& scene, const SequenceJob& job, InterruptSignals& signals) {
  // --- What to render, checked before the first pixel ---------------------------------------
  prepare_output(job);
  const std::vector<int> frames = frames_to_render(job);
  const int total = job.range.end - job.range.begin;
  if (frames.empty()) {
    if (!job.quiet) {
      std::fprintf(stderr, "rotviz: all %d frames of %d:%d are complete in %s; nothing to do\n",
                   total, job.range.begin, job.range.end, job.out.c_str());
    }
    return 0;
  }
  if (!job.quiet && static_cast<int>(frames.size()) < total) {
    std::fprintf(stderr, "rotviz: %d of %d frames are complete in %s; rendering the other %zu\n",
                 total - static_cast<int>(frames.size()), total, job.out.c_str(), frames.size());
  }
  // Every frame's scene is evaluated first, so a bad value cannot stop a sequence half-way (for
  // 100000 frames that takes seconds: a stop signal is honoured here too). The scenes are not
  // kept but evaluated again as they are rendered: kMaxFrames of them would not fit in memory.
  for (int f : frames) {
    int signal = signals.received();
    try {
      if (signal == 0) scene::evaluate(scene.description, scene.params, f, signals.stop_check());
    } catch (const scene::EvaluationStopped& e) {
      signal = e.signal();
    }
    if (signal != 0) {
      std::fprintf(stderr, "rotviz: stopped by %s before the first frame; nothing was written\n",
                   signal_name(signal));
      return interrupted_status(signal);
    }
  }

  // --- Render frame n+1 while a worker hands frame n to the sink ----------------------------
  // The sink first (a missing ffmpeg is reported before the renderer starts), the writer after
  // it: the writer drains into the sink before the sink is destroyed. A sink of several passes
  // (a GIF) takes every frame each pass: they are rendered again, to the same pixels.
  const std::unique_ptr<FrameSink> sink = make_sink(job);
  const int passes = sink->passes();
  Progress progress(static_cast<int>(frames.size()) * passes, job.quiet);
  Context context;
  Renderer gl_renderer(context);
  SupersampledRenderer renderer(gl_renderer, job.options, job.supersample);
  FrameWriter writer(*sink, 1, 4);
  std::size_t done = 0;  // frames of the current pass
  int pass = 0;
  for (; pass < passes && signals.received() == 0; ++pass) {
    if (pass > 0) sink->next_pass();
    for (done = 0; done < frames.size() && signals.received() == 0; ++done) {
      scene::Scene frame;
      try {
        frame =
            scene::evaluate(scene.description, scene.params, frames[done], signals.stop_check());
      } catch (const scene::EvaluationStopped&) {
        break;  // signals.received() holds the signal: the loops end and report it below
      }
      Image image = writer.take_buffer();
      renderer.render(frame, image);
      writer.submit(std::move(image), frames[done]);
      progress.frame_done();
    }
    writer.finish();  // the queued frames are complete: a PNG sequence keeps them
  }

  // --- Stopped by a signal: complete files only ---------------------------------------------
  if (const int signal = signals.received();
      signal != 0 && (pass < passes || done < frames.size())) {
    progress.end();
    if (job.video) {
      // `pass` counts the pass that was running, from 1 (the loop stepped past it).
      const std::string of_pass =
          passes > 1 ? " of pass " + std::to_string(pass) + " of " + std::to_string(passes) : "";
      std::fprintf(stderr, "rotviz: stopped by %s after %zu of %zu frames%s; %s was not written\n",
                   signal_name(signal), done, frames.size(), of_pass.c_str(), job.out.c_str());
    } else {
      std::fprintf(stderr,
                   "rotviz: stopped by %s after %zu of %zu frames; the frames in %s are complete "
                   "(--resume renders the rest)\n",
                   signal_name(signal), done, frames.size(), job.out.c_str());
    }
    return interrupted_status(signal);  // the video sink, not committed, removes its file
  }
  sink->commit();
  progress.summary(static_cast<int>(frames.size()), job.out);
  return 0;
}

}  // namespace rotviz
