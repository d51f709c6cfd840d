// Fuzz target: a scene file as `rotviz render FILE.json` reads it. The bytes are parsed as scene
// JSON and, when valid, the still frame is evaluated with the default parameters. A SceneError
// is the expected answer to bad input, and its message is printable (valid UTF-8, one line, no
// control character: issue 18) whatever bytes it quotes; anything else escaping, a message that
// is not printable (abort), a crash, a hang or a sanitizer finding is a bug.
#include "scene/evaluate.hpp"
#include "scene/scene_description.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_limits.hpp"
#include "strict_json.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rotviz::scene;
  if (size > kMaxSceneFileBytes) return 0;  // load_scene refuses such files unread
  try {
    const SceneDescription d =
        parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const ParameterSet params(d.parameters);
    evaluate(d, params, still_frame(d, params));
  } catch (const SceneError& e) {
    if (!rotviz::fuzz::printable_message(e.what())) std::abort();
  }
  return 0;
}
