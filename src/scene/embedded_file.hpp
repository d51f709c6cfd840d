#pragma once
// A file compiled into the binary at build time (cmake/embed.cmake): shaders and preset scenes,
// so rotviz runs from any directory.
#include <string_view>
#include <vector>

namespace rotviz {

struct EmbeddedFile {
  std::string_view name;  // file name without directory, e.g. "rotating-frame.json"
  std::string_view bytes;
};

}  // namespace rotviz
