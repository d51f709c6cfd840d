#pragma once
// A linked GLSL program built from shaders embedded at build time (shaders/*.vert, *.frag).
#include "render/gl_object.hpp"

#include <string_view>

namespace rotviz {

class Shader {
 public:
  /// Compiles and links; throws RenderError with the driver's info log on failure.
  Shader(std::string_view vertex_name, std::string_view fragment_name);
  GLuint id() const { return program_.id(); }
  GLint uniform(const char* name) const;  // -1 when the uniform is unused (then glUniform ignores it)

 private:
  GlProgram program_;
};

}  // namespace rotviz
