#include "output/video_writer.hpp"

#include "output/output_error.hpp"

#include <unistd.h>
#include <algorithm>
#include <cassert>
#include <cstdio>

namespace rotviz {
namespace {

// Appends the space-separated words of `text` (none of them contains a space).
void words(std::vector<std::string>& args, const std::string& text) {
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find(' ', start), text.size());
    args.push_back(text.substr(start, end - start));
    start = end + 1;
  }
}

std::string decimal(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace

const char* video_format_name(VideoFormat format) {
  switch (format) {
    case VideoFormat::mp4:
      return "mp4";
    case VideoFormat::gif:
      return "gif";
    case VideoFormat::webm:
      return "webm";
  }
  return "?";
}

int video_passes(VideoFormat format) {
  return format == VideoFormat::gif ? 2 : 1;
}

std::vector<std::string> ffmpeg_arguments(const VideoSpec& spec, int pass,
                                          const std::string& output, const std::string& palette) {
  assert(pass >= 0 && pass < video_passes(spec.format) && "no such pass");
  std::vector<std::string> a;
  // The input: raw straight-alpha RGBA frames on stdin, row 0 at the top.
  words(a, "ffmpeg -hide_banner -nostdin -nostats -loglevel error -f rawvideo -pix_fmt rgba");
  a.insert(a.end(), {"-video_size", std::to_string(spec.width) + "x" + std::to_string(spec.height),
                     "-framerate", decimal(spec.fps), "-i", "pipe:0"});
  switch (spec.format) {
    case VideoFormat::mp4:
      // BT.709 matrix and tags (HD players assume them; swscale's default is BT.601).
      // ultrafast at CRF 18: measured here it costs 5.6 CPU-ms a 1280x720 frame against
      // veryfast's 8.8, with no visible difference on these figures; the file is about 4x
      // larger (0.9 MB for 120 frames). See docs/benchmarks.md.
      words(a, "-vf scale=out_color_matrix=bt709:out_range=tv -c:v libx264 -preset ultrafast");
      words(a, "-crf 18 -pix_fmt yuv420p -colorspace bt709 -color_primaries bt709");
      words(a, "-color_trc bt709 -color_range tv -movflags +faststart -f mp4");
      break;
    case VideoFormat::gif:
      // One palette from every frame (stats_mode=full), then the frames mapped with it. The
      // palette goes through a file: ffmpeg's `split[a][b];[a]palettegen=stats_mode=full[p];
      // [b][p]paletteuse` writes the same bytes but holds every frame until palettegen answers
      // at the end of the input (paletteuse keeps its one palette frame for all frames).
      if (pass == 0) {
        words(a, "-vf palettegen=stats_mode=full -update 1 -c:v png -f image2");
        a.insert(a.end(), {"-y", "file:" + palette});
        return a;
      }
      a.insert(a.end(), {"-f", "png_pipe", "-i", "file:" + palette});
      words(a, "-lavfi [0:v][1:v]paletteuse -f gif");
      break;
    case VideoFormat::webm:
      // Constant quality (-b:v 0); alpha goes into a second VP9 stream (alpha_mode=1).
      words(a, "-c:v libvpx-vp9 -pix_fmt yuva420p -crf 30 -b:v 0 -deadline good -cpu-used 4");
      // bitexact: the Matroska muxer's segment and track UIDs are otherwise random, so two runs
      // would differ in those bytes.
      words(a, "-row-mt 1 -fflags +bitexact -f webm");
      break;
  }
  a.insert(a.end(), {"-y", "file:" + output});  // file: so that "a:b/x.mp4" is not a protocol
  return a;
}

namespace {

// The temporary file's descriptor is closed at once: ffmpeg opens the file by name.
void close_descriptor(TemporaryFile& temp) {
  close(temp.release_fd());
}

}  // namespace

VideoWriter::VideoWriter(std::string path, const VideoSpec& spec)
    : temp_(std::move(path)), spec_(spec) {
  assert(spec.width > 0 && spec.height > 0 && spec.fps > 0 && "a video needs a size and a rate");
  close_descriptor(temp_);
  if (video_passes(spec.format) > 1) close_descriptor(palette_.emplace(temp_.target()));
  start_ffmpeg();
}

VideoWriter::~VideoWriter() = default;  // ffmpeg_ is killed first, then the files removed

void VideoWriter::start_ffmpeg() {
  next_index_ = -1;
  try {
    ffmpeg_.emplace(
        ffmpeg_arguments(spec_, pass_, temp_.path(), palette_ ? palette_->path() : std::string()));
  } catch (const ProgramNotFound&) {
    throw OutputError("cannot write '" + temp_.target() +
                      "': ffmpeg is not installed (not found on PATH); it is Debian's ffmpeg "
                      "package: apt-get install ffmpeg");
  }
}

void VideoWriter::write(const Image& image, int index) {
  assert(image.width == spec_.width && image.height == spec_.height &&
         "every frame of a video has the video's size");
  assert((next_index_ < 0 || index == next_index_) && "video frames come in order");
  next_index_ = index + 1;
  if (!ffmpeg_->write_stdin(image.rgba.data(), image.rgba.size())) {
    fail_with_ffmpeg_error("at frame " + std::to_string(index) +
                           (pass_ + 1 < passes() ? " of the palette pass" : ""));
  }
}

void VideoWriter::next_pass() {
  assert(pass_ + 1 < passes() && "next_pass() after the last pass");
  const int status = ffmpeg_->close_and_wait();
  if (status != 0) {
    fail_with_ffmpeg_error("making the palette (exit status " + std::to_string(status) + ")");
  }
  ++pass_;
  start_ffmpeg();
}

void VideoWriter::commit() {
  assert(pass_ + 1 == passes() && "commit() before the last pass");
  const int status = ffmpeg_->close_and_wait();
  if (status != 0)
    fail_with_ffmpeg_error("finishing the file (exit status " + std::to_string(status) + ")");
  temp_.rename_to_target();
}

void VideoWriter::fail_with_ffmpeg_error(const std::string& when) {
  ffmpeg_->close_and_wait();
  const std::string line = ffmpeg_->last_error_line();
  throw OutputError("cannot write '" + temp_.target() + "': ffmpeg failed " + when +
                    (line.empty() ? std::string() : ": " + line));
}

}  // namespace rotviz
