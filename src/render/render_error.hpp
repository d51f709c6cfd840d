#pragma once
#include "so3/error.hpp"

#include <string>

namespace rotviz {

// A failure of the environment while rendering: no context, a shader that does not compile,
// an image larger than the renderer can allocate. Carries a one-line message for the CLI.
class RenderError : public Error {
 public:
  explicit RenderError(const std::string& what) : Error(ErrorKind::render, what) {}
};

}  // namespace rotviz
