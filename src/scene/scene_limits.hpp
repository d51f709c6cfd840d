#pragma once
// The documented limits of scene input (docs/hardening.md). Scene files come from other
// people; each limit keeps a hostile or mistaken file from exhausting memory, time or the stack,
// and each is checked before the memory or work it bounds, with one clear SceneError beyond it.
// The presets stay far below every limit.
#include <cstddef>

namespace rotviz::scene {

// --- Reading a scene file ------------------------------------------------------------------
/// The largest scene file read (bytes); checked from the file size before it is read.
constexpr std::size_t kMaxSceneFileBytes = 4u << 20;
/// The deepest nesting of JSON arrays and objects (presets: 8); checked while parsing, so a
/// file of 4 MB of '[' is refused before the nested values exist (they would be destroyed and
/// read recursively).
constexpr int kMaxJsonDepth = 64;
/// The most elements and parameters a scene declares.
constexpr std::size_t kMaxElements = 10000;
constexpr std::size_t kMaxParameters = 1000;
/// The most points of one tube and choices of one choice parameter.
constexpr std::size_t kMaxTubePoints = 20000;
constexpr std::size_t kMaxChoices = 100;
/// A scene's name becomes the default output file renders/NAME.png: 1..64 characters of
/// [A-Za-z0-9_.-], not starting with '.', so it can never name another directory.
constexpr std::size_t kMaxNameLength = 64;
/// Title and description (the title is written into every PNG's iTXt chunk).
constexpr std::size_t kMaxTextBytes = 64u << 10;
/// Deepest nesting of parentheses, brackets and unary signs in one expression.
constexpr int kMaxExpressionDepth = 64;

// --- Evaluating one frame ------------------------------------------------------------------
/// Timeline frame count.
constexpr int kMaxFrames = 100000;
/// Samples of one trail and of one orbit.
constexpr int kMaxTrailSamples = 20000;
constexpr int kMaxOrbitSamples = 20000;
/// Ticks and arrowheads of one orbit.
constexpr int kMaxOrbitMarks = 360;
/// Latitude or longitude lines of one sphere_grid.
constexpr int kMaxGridLines = 64;
/// Family copies per side of one gimbal.
constexpr int kMaxGimbalFamily = 12;
/// Primitives (arrows, spheres, tubes, rings, patches) of one frame.
constexpr std::size_t kMaxPrimitives = 100000;
/// Text labels of one frame, and the longest label (bytes of its text with its {fields}
/// filled in: one line beside a point; 1000 of them at this length draw about 9 million
/// vertices, 180 MB).
constexpr std::size_t kMaxLabels = 1000;
constexpr std::size_t kMaxLabelBytes = 256;
/// Points of all tubes of one frame together (24 bytes each: 24 MB at the limit).
constexpr std::size_t kMaxPointsPerFrame = 1000000;
/// Expression nodes evaluated for the samples of all trails of one frame together: a trail
/// evaluates its rotation once a sample (presets: under 10^4; about 0.1 s at the limit).
constexpr std::size_t kMaxTrailWork = 2000000;

}  // namespace rotviz::scene
