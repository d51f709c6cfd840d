#pragma once
// What `rotviz render` writes for an animation: PNG files, or a video (MP4, GIF, WebM), chosen
// by --format or by -o's extension.
#include "output/video_writer.hpp"

#include <optional>
#include <string>

namespace rotviz {

/// `format`: "", "png", "mp4", "gif" or "webm". Empty: from `out`'s extension (.mp4, .gif,
/// .webm; anything else is PNG). Nullopt for PNG. Throws UsageError for an unknown
/// --format, or one that contradicts a known extension of `out`.
std::optional<VideoFormat> choose_video_format(const std::string& format, const std::string& out);

/// The file extension of a video format, with the dot: ".mp4".
std::string video_extension(VideoFormat format);

/// The frames per second a video may have. Far below the minimum ffmpeg fails part-way (issue
/// 31: 1e-300 was accepted and failed at frame 22); 0.01 (a frame every 100 s) encodes in all
/// three formats and lies within a GIF's longest frame delay (655.35 s).
constexpr double kMinVideoFps = 0.01;
constexpr double kMaxVideoFps = 240;

/// Checks what a video format allows: MP4 has no alpha (`transparent` is refused) and needs an
/// even width and height (H.264 with yuv420p halves the chroma); `fps` in [kMinVideoFps,
/// kMaxVideoFps]. Throws UsageError with a one-line message.

void check_video_options(VideoFormat format, int width, int height, bool transparent, double fps);

}  // namespace rotviz
