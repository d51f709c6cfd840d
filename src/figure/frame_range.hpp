#pragma once
// Parsing of the render command's --size WxH and --frames A:B.
#include <string>

namespace rotviz {

struct Size {
  int width = 0;
  int height = 0;
};

/// "1280x720" → {1280, 720}. Throws UsageError with a one-line message for
/// anything else, for a zero side, or beyond the renderer's limits.
Size parse_size(const std::string& text);

struct FrameRange {
  int begin = 0;  // first frame
  int end = 0;    // one past the last frame
};

/// "A:B" (half-open), "A:" (to the end), ":B", ":" (all). Checked against `frames`.
/// Throws UsageError, naming `option`, for a malformed or empty range or one outside
/// [0, frames].
FrameRange parse_frame_range(const std::string& text, int frames,
                             const std::string& option = "--frames");

}  // namespace rotviz
