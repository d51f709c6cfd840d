#include "render/gl.hpp"

namespace rotviz {

#define ROTVIZ_GL_DEFINE(name, type) type name = nullptr;
ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_DEFINE)
#undef ROTVIZ_GL_DEFINE

std::vector<std::string> load_gl_functions(GlProc (*lookup)(const char* name)) {
  std::vector<std::string> missing;
#define ROTVIZ_GL_LOAD(name, type)              \
  name = reinterpret_cast<type>(lookup(#name)); \
  if (name == nullptr) missing.emplace_back(#name);
  ROTVIZ_GL_FUNCTIONS(ROTVIZ_GL_LOAD)
#undef ROTVIZ_GL_LOAD
  return missing;
}

}  // namespace rotviz
