// Fuzz target: a `rotviz view --script` file, parsed as the viewer parses it. parse_script
// either returns steps within the documented limits or throws UsageError with one
// printable line (valid UTF-8, no control character: issue 18, abort otherwise); any other
// exception, a crash, a hang or a sanitizer finding is a bug.
#include "app/viewer/ui_script.hpp"
#include "figure/usage_error.hpp"
#include "strict_json.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <variant>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<rotviz::ScriptStep> steps = rotviz::parse_script(text, "fuzz.json");
    if (steps.size() > rotviz::kMaxScriptSteps) std::abort();
    for (const rotviz::ScriptStep& s : steps) {
      if (const auto* f = std::get_if<rotviz::FramesStep>(&s)) {
        if (f->frames < 0 || f->frames > rotviz::kMaxScriptFrames) std::abort();
      }
    }
  } catch (const rotviz::UsageError& e) {
    if (!rotviz::fuzz::printable_message(e.what())) std::abort();
  }
  return 0;
}
