#pragma once
#include <stdexcept>
#include <string>

namespace rotviz {

// A failure of the environment while rendering: no context, a shader that does not compile,
// an image larger than the renderer can allocate. Carries a one-line message for the CLI.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace rotviz
