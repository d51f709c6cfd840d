#pragma once
// The viewer's scripts: off-screen interaction through the real widgets, as a JSON array of
// steps (docs/cli.md, "rotviz view"):
//   {"frames": N}                          advance N frames
//   {"click": "LABEL"}                     move to the widget with that visible label, click
//   {"drag": "LABEL", "dx": px, "dy": px}  press on it, move by (dx, dy), release
//   {"type": "LABEL", "text": "0"}         ctrl+click it (text entry), type, Enter
//   {"key": "Space"}                       press and release a key
//   {"move": [x, y]}  {"press": "left"}  {"release": "left"}  {"scroll": dy}
//   {"screenshot": "PATH.png"}             write the window as it is now
//   {"wait_reload": MS}                    with --watch: wait up to MS ms for the scene file to
//                                          be saved, re-read it, draw a frame (fails on timeout)
#include <string>
#include <variant>
#include <vector>

namespace rotviz {

struct FramesStep { int frames; };
struct ClickStep { std::string label; };
struct DragStep { std::string label; double dx, dy; };
struct TypeStep { std::string label, text; };
struct KeyStep { std::string key; };
struct MoveStep { double x, y; };
struct ButtonStep { int button; bool down; };  // 0 left, 1 right, 2 middle
struct ScrollStep { double dy; };
struct ScreenshotStep { std::string path; };
struct WaitReloadStep {
  int timeout_ms;
};

using ScriptStep = std::variant<FramesStep, ClickStep, DragStep, TypeStep, KeyStep, MoveStep,
                                ButtonStep, ScrollStep, ScreenshotStep, WaitReloadStep>;

/// The keys a script may press.
const std::vector<std::string>& script_keys();

/// Limits: at most 10,000 steps, each {"frames"} at most 100,000, texts at most 256 bytes.
inline constexpr std::size_t kMaxScriptSteps = 10000;
inline constexpr int kMaxScriptFrames = 100000;
/// The longest wait of one {"wait_reload"} step: ten minutes.
inline constexpr int kMaxReloadWaitMs = 600000;

/// Parses a script. Throws UsageError "ORIGIN: step N: what is wrong (allowed ...)".
std::vector<ScriptStep> parse_script(const std::string& json_text, const std::string& origin);

}  // namespace rotviz
