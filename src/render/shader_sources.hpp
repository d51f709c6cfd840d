#pragma once
// The shaders under shaders/, embedded at build time (cmake/embed.cmake).
#include "scene/embedded_file.hpp"

namespace rotviz {

const std::vector<EmbeddedFile>& shader_sources();

}  // namespace rotviz
