#include "figure/output_format.hpp"
#include "figure/usage_error.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace rotviz {
namespace {

constexpr VideoFormat kVideoFormats[] = {VideoFormat::mp4, VideoFormat::gif, VideoFormat::webm};

std::optional<VideoFormat> video_format_named(const std::string& name) {
  for (VideoFormat f : kVideoFormats) {
    if (name == video_format_name(f)) return f;
  }
  return std::nullopt;
}

}  // namespace

std::string video_extension(VideoFormat format) {
  return std::string(".") + video_format_name(format);
}

std::optional<VideoFormat> choose_video_format(const std::string& format, const std::string& out) {
  const std::string extension = std::filesystem::path(out).extension().string();
  const std::optional<VideoFormat> by_extension =
      extension.size() > 1 ? video_format_named(extension.substr(1)) : std::nullopt;
  if (format.empty()) return by_extension;
  const std::optional<VideoFormat> chosen = video_format_named(format);
  if (!chosen && format != "png") {
    throw UsageError("--format " + format + ": expected png, mp4, gif or webm");
  }
  if ((by_extension || extension == ".png") && by_extension != chosen) {
    throw UsageError("--format " + format + " contradicts -o " + out +
                     "; give one of them, or make them agree");
  }
  return chosen;
}

void check_video_options(VideoFormat format, int width, int height, bool transparent, double fps) {
  if (format == VideoFormat::mp4 && transparent) {
    throw UsageError(
        "--transparent: an MP4 (H.264, yuv420p) has no alpha channel; write a .webm (VP9 with "
        "alpha) or a PNG sequence for a transparent animation");
  }
  if (format == VideoFormat::mp4 && (width % 2 != 0 || height % 2 != 0)) {
    throw UsageError("--size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": an MP4 (H.264, yuv420p) needs an even width and height");
  }
  if (!(fps >= kMinVideoFps && fps <= kMaxVideoFps)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--fps %g (or the scene's timeline.fps): a video's frames per second must lie "
                  "in [%g, %g]",
                  fps, kMinVideoFps, kMaxVideoFps);
    throw UsageError(text);
  }
}

}  // namespace rotviz
