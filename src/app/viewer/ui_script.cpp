#include "app/viewer/ui_script.hpp"

#include "figure/usage_error.hpp"
#include "scene/json_field.hpp"
#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace rotviz {
namespace {

using nlohmann::json;
using scene::kQuotedChars;
using scene::printable_text;

constexpr std::size_t kMaxText = 256;
constexpr double kMaxPixels = 1e6;  // |dx|, |dy|, |x|, |y|, |scroll|

struct StepReader {
  const json& j;
  std::string where;

  // The message quotes the script's own text (keys, names): kept printable (issue 18).
  [[noreturn]] void fail(const std::string& what) const {
    throw UsageError(printable_text(where + ": " + what));
  }
  std::string text(const char* key) const {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string()) fail(std::string("\"") + key + "\" must be a string");
    std::string s = it->get<std::string>();
    if (s.size() > kMaxText) fail(std::string("\"") + key + "\" is longer than 256 bytes");
    return s;
  }
  double number(const json& v, const char* what) const {
    if (!v.is_number()) fail(std::string(what) + " must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || std::abs(x) > kMaxPixels) fail(std::string(what) + " must be a finite number within ±1e6");
    return x;
  }
  double number(const char* key) const {
    const auto it = j.find(key);
    if (it == j.end()) fail(std::string("\"") + key + "\" is missing");
    return number(*it, key);
  }
  void only(std::initializer_list<const char*> keys) const {
    for (const auto& [k, v] : j.items()) {
      bool known = false;
      for (const char* key : keys) known |= k == key;
      if (!known) fail("unknown key \"" + printable_text(k, kQuotedChars) + "\" here");
    }
  }
  int button(const char* key) const {
    const std::string b = text(key);
    if (b == "left") return 0;
    if (b == "right") return 1;
    if (b == "middle") return 2;
    fail("button '" + printable_text(b, kQuotedChars) + "' (allowed: left, right, middle)");
  }
};

}  // namespace

const std::vector<std::string>& script_keys() {
  static const std::vector<std::string> keys = {"Space", "Enter", "Escape", "Tab", "Backspace",
                                                "Left", "Right", "Up", "Down"};
  return keys;
}

std::vector<ScriptStep> parse_script(const std::string& json_text, const std::string& origin) {
  json j;
  try {
    j = scene::parse_json_text(json_text, origin);
  } catch (const scene::SceneError& e) {  // syntax, nesting, a number beyond a double (1e999)
    throw UsageError(e.what());
  }
  if (!j.is_array())
    throw UsageError(printable_text(origin) + ": a script is a JSON array of steps");
  if (j.size() > kMaxScriptSteps) {
    throw UsageError(printable_text(origin) + ": more than " + std::to_string(kMaxScriptSteps) +
                     " steps");
  }
  std::vector<ScriptStep> steps;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const StepReader r{j[i], origin + ": step " + std::to_string(i + 1)};
    if (!j[i].is_object() || j[i].empty()) r.fail("a step is an object such as {\"frames\": 1}");
    const std::string kind = j[i].begin().key();
    if (j[i].contains("frames")) {
      r.only({"frames"});
      const double n = r.number("frames");
      if (n < 0 || n > kMaxScriptFrames || n != std::floor(n)) {
        r.fail("\"frames\" must be a whole number in [0, 100000]");
      }
      steps.push_back(FramesStep{static_cast<int>(n)});
    } else if (j[i].contains("click")) {
      r.only({"click"});
      steps.push_back(ClickStep{r.text("click")});
    } else if (j[i].contains("drag")) {
      r.only({"drag", "dx", "dy"});
      steps.push_back(DragStep{r.text("drag"), r.number("dx"), r.number("dy")});
    } else if (j[i].contains("type")) {
      r.only({"type", "text"});
      steps.push_back(TypeStep{r.text("type"), r.text("text")});
    } else if (j[i].contains("key")) {
      r.only({"key"});
      const std::string key = r.text("key");
      bool known = false;
      for (const std::string& k : script_keys()) known |= k == key;
      if (!known) {
        std::string allowed;
        for (const std::string& k : script_keys()) allowed += (allowed.empty() ? "" : ", ") + k;
        r.fail("key '" + printable_text(key, kQuotedChars) + "' (allowed: " + allowed + ")");
      }
      steps.push_back(KeyStep{key});
    } else if (j[i].contains("move")) {
      r.only({"move"});
      const json& m = j[i]["move"];
      if (!m.is_array() || m.size() != 2) r.fail("\"move\" must be [x, y]");
      steps.push_back(MoveStep{r.number(m[0], "x"), r.number(m[1], "y")});
    } else if (j[i].contains("press")) {
      r.only({"press"});
      steps.push_back(ButtonStep{r.button("press"), true});
    } else if (j[i].contains("release")) {
      r.only({"release"});
      steps.push_back(ButtonStep{r.button("release"), false});
    } else if (j[i].contains("scroll")) {
      r.only({"scroll"});
      steps.push_back(ScrollStep{r.number("scroll")});
    } else if (j[i].contains("screenshot")) {
      r.only({"screenshot"});
      const std::string path = r.text("screenshot");
      if (path.size() < 5 || path.substr(path.size() - 4) != ".png") {
        r.fail("\"screenshot\" must name a .png file");
      }
      steps.push_back(ScreenshotStep{path});
    } else if (j[i].contains("wait_reload")) {
      r.only({"wait_reload"});
      const double ms = r.number("wait_reload");
      if (ms < 0 || ms > kMaxReloadWaitMs || ms != std::floor(ms)) {
        r.fail("\"wait_reload\" must be a whole number of milliseconds in [0, 600000]");
      }
      steps.push_back(WaitReloadStep{static_cast<int>(ms)});
    } else {
      r.fail("unknown step \"" + printable_text(kind, kQuotedChars) +
             "\" (allowed: frames, click, drag, type, key, move, press, release, scroll, "
             "screenshot, wait_reload)");
    }
  }
  return steps;
}

}  // namespace rotviz
