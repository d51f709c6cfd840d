#pragma once
// The render command's --strip F1,F2,...: several frames side by side in one PNG, a handout
// of an animation (e.g. euler-gimbal's approach to the singularity).
#include "render/image.hpp"

#include <string>
#include <vector>

namespace rotviz {

/// Most frames in one strip.
constexpr int kMaxStripFrames = 32;
/// Widest strip, in pixels (the widest image `rotviz diff` reads).
constexpr int kMaxStripWidth = 16384;

/// "0,60,100,118,120" → {0, 60, 100, 118, 120}: 1..kMaxStripFrames whole numbers in
/// [0, frames), repeats allowed, in the order given. Throws std::invalid_argument with a
/// one-line message for anything else.
std::vector<int> parse_frame_list(const std::string& text, int frames);

/// The images left to right in one image. Precondition: at least one image, all the same size.
Image tile_horizontally(const std::vector<Image>& tiles);

}  // namespace rotviz
