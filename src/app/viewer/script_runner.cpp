#include "app/viewer/script_runner.hpp"

#include "figure/usage_error.hpp"
#include "output/png.hpp"

#include <cmath>
#include <stdexcept>

namespace rotviz {
namespace {

class Hand {
 public:
  Hand(Viewer& viewer, const std::function<void(const Viewer&)>& present)
      : viewer_(viewer), present_(present) {}

  // One frame with the current state; keys, text and wheel last that frame only.
  void frame() {
    viewer_.frame(input_);
    if (present_) present_(viewer_);
    input_.keys.clear();
    input_.text.clear();
    input_.wheel = 0;
  }
  void move(const Eigen::Vector2d& to) {
    input_.mouse = to;
    frame();
  }
  void button(int b, bool down) {
    input_.buttons[b] = down;
    frame();
  }
  void key(const std::string& k) {
    input_.keys.push_back(k);
    frame();
    frame();  // released
  }
  void type(const std::string& text) {
    input_.text = text;
    frame();
  }
  void ctrl(bool down) { input_.ctrl = down; }
  void scroll(double dy) {
    input_.wheel = dy;
    frame();
  }

  // The centre of the widget labelled `label`, from the last frame drawn.
  Eigen::Vector2d find(const std::string& label, std::size_t step, const char* what) const {
    std::string seen;
    for (const Widget& w : viewer_.widgets()) {
      if (w.label == label) return 0.5 * (w.min + w.max);
      if (!w.label.empty()) seen += (seen.empty() ? "" : ", ") + ("'" + w.label + "'");
    }
    throw UsageError("script step " + std::to_string(step) + " (" + what +
                     "): no control labelled '" + label + "' on screen; visible: " + seen);
  }

 private:
  Viewer& viewer_;
  const std::function<void(const Viewer&)>& present_;
  UiInput input_;
};

// One step as the frames of input a hand makes.
struct Player {
  Hand& hand;
  Viewer& viewer;
  const ReloadWait& wait_reload;
  std::size_t n;  // the step's number, from 1

  void operator()(const FramesStep& s) const {
    for (int k = 0; k < s.frames; ++k) hand.frame();
  }
  void operator()(const ClickStep& s) const {
    hand.move(hand.find(s.label, n, "click"));
    hand.button(0, true);
    hand.button(0, false);
  }
  void operator()(const DragStep& s) const {
    // Eight moves of an eighth each, as a hand drags.
    const Eigen::Vector2d from = hand.find(s.label, n, "drag");
    hand.move(from);
    hand.button(0, true);
    for (int k = 1; k <= 8; ++k) hand.move(from + Eigen::Vector2d(s.dx, s.dy) * k / 8.0);
    hand.button(0, false);
  }
  void operator()(const TypeStep& s) const {
    // ImGui's text entry on a slider or drag: ctrl+click, the text replaces the value, Enter.
    hand.move(hand.find(s.label, n, "type"));
    hand.ctrl(true);
    hand.button(0, true);
    hand.button(0, false);
    hand.ctrl(false);
    hand.type(s.text);
    hand.key("Enter");
  }
  void operator()(const KeyStep& s) const { hand.key(s.key); }
  void operator()(const MoveStep& s) const { hand.move({s.x, s.y}); }
  void operator()(const ButtonStep& s) const { hand.button(s.button, s.down); }
  void operator()(const ScrollStep& s) const { hand.scroll(s.dy); }
  void operator()(const ScreenshotStep& s) const { save_png(s.path, viewer.pixels()); }
  void operator()(const WaitReloadStep& s) const {
    const std::string where = "script step " + std::to_string(n) + " (wait_reload)";
    if (!wait_reload) throw UsageError(where + ": the viewer watches no file (--watch)");
    if (!wait_reload(s.timeout_ms)) {
      throw UsageError(where + ": the scene file was not saved within " +
                       std::to_string(s.timeout_ms) + " ms");
    }
    hand.frame();  // the panel of the new scene, or the error under the last good figure
  }
};

}  // namespace

void run_script(const std::vector<ScriptStep>& steps, Viewer& viewer,
                const std::function<void(const Viewer&)>& present, const ReloadWait& wait_reload) {
  Hand hand(viewer, present);
  hand.frame();  // the first frame lays the controls out
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::visit(Player{hand, viewer, wait_reload, i + 1}, steps[i]);
  }
}

}  // namespace rotviz
