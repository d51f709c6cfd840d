#include "app/error_report.hpp"

#include "scene/scene_error.hpp"
#include "scene/user_text.hpp"
#include "so3/error.hpp"

#include <cstdio>
#include <new>

namespace rotviz {

std::string error_message(const std::exception& e, const SceneArguments* scene) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return "out of memory";
  std::string message = e.what();
  if (const auto* error = dynamic_cast<const Error*>(&e)) {
    if (error->kind() == ErrorKind::render) message = "render error: " + message;
    if (const auto* s = dynamic_cast<const scene::SceneError*>(&e); s && scene) {
      message = located(*s, *scene);
    }
  }
  return scene::printable_text(message);
}

int report_error(const std::exception& e, const SceneArguments* scene, const std::string& suffix) {
  const std::string line = "rotviz: " + error_message(e, scene) + suffix + "\n";
  std::fputs(line.c_str(), stderr);
  return kErrorStatus;
}

}  // namespace rotviz
