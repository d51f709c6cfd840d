// Fuzz target: `--set name=value` as `rotviz render` applies it. Each line of the input is one
// assignment, applied in order to the parameters of the presets rotating-frame (vec3, angle,
// integer, boolean) and euler-gimbal (choice), first in radians and then with --degrees; the
// frame count and still frame are then computed from the values that were accepted (evaluating
// whole scenes is the scene_json target's work, and made this one 100 times slower). A
// SceneError is the expected answer to a bad assignment, with a printable message (valid UTF-8,
// no control character: issue 18; abort otherwise); anything else is a bug.
#include "scene/evaluate.hpp"
#include "scene/preset.hpp"
#include "scene/scene_error.hpp"
#include "strict_json.hpp"

#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotviz::scene;
  static const std::vector<SceneDescription> presets = {load_scene("rotating-frame"),
                                                        load_scene("euler-gimbal")};
  const std::string input(reinterpret_cast<const char*>(data), size);
  for (const SceneDescription& d : presets) {
    for (const bool degrees : {false, true}) {
      ParameterSet params(d.parameters);
      std::istringstream lines(input);
      for (std::string line; std::getline(lines, line);) {
        try {
          params.set(line, degrees);
        } catch (const SceneError& e) {
          if (!rotviz::fuzz::printable_message(e.what())) std::abort();
        }
      }
      try {
        still_frame(d, params);
      } catch (const SceneError& e) {
        if (!rotviz::fuzz::printable_message(e.what())) std::abort();
      }
    }
  }
  return 0;
}
