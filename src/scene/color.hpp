#pragma once
// Colours are sRGB with straight alpha, each channel in [0, 1].
#include <string>
#include <vector>

namespace rotviz::scene {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

/// The palette of design.md: x red, y green, z blue; world frame muted, body frames saturated;
/// one warning colour for singularities. Names: "x", "y", "z", "x-muted", "y-muted", "z-muted",
/// "axis", "trail-x", "trail-y", "trail-z", "warning", "neutral", "point".
/// Also accepts "#rrggbb" and "#rrggbbaa". Throws SceneError for anything else.
Color parse_color(const std::string& text);
/// The palette's names, in that order.
std::vector<std::string> color_names();

/// The colour for text naming something of colour `c`: opaque and 30% darker, so thin strokes
/// keep their contrast against a white page.
Color ink(const Color& c);

}  // namespace rotviz::scene
