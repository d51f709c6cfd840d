#pragma once
// Proportions and colours of a frame triad's arrows, shared by the `frame` element and the body
// of a `gimbal`, so a body triad looks the same wherever it is drawn.

namespace rotviz::scene {

/// Arrow proportions relative to the frame's scale (the arrow length), and the palette names of
/// the x, y and z arrows.
struct FrameStyle {
  double radius, head_radius, head_length;
  const char* colors[3];
};
inline constexpr FrameStyle kBodyStyle{0.024, 0.062, 0.17, {"x", "y", "z"}};
inline constexpr FrameStyle kWorldStyle{0.013, 0.038, 0.11, {"x-muted", "y-muted", "z-muted"}};

}  // namespace rotviz::scene
