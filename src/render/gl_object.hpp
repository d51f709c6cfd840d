#pragma once
// RAII ownership of OpenGL object names: one move-only handle per kind, deleted with the
// matching glDelete* when it goes out of scope. Requires a current context for its lifetime.
#include "render/gl.hpp"

#include <utility>

namespace rotviz {

template <void (*Delete)(GLuint)>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(GLuint id) : id_(id) {}
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GLuint id() const { return id_; }
  void reset() {
    if (id_ != 0) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) {
  glDeleteBuffers(1, &id);
}
inline void vertex_array(GLuint id) {
  glDeleteVertexArrays(1, &id);
}
inline void framebuffer(GLuint id) {
  glDeleteFramebuffers(1, &id);
}
inline void renderbuffer(GLuint id) {
  glDeleteRenderbuffers(1, &id);
}
inline void texture(GLuint id) {
  glDeleteTextures(1, &id);
}
inline void shader(GLuint id) {
  glDeleteShader(id);
}
inline void program(GLuint id) {
  glDeleteProgram(id);
}
}  // namespace gl_delete

using GlBuffer = GlObject<gl_delete::buffer>;
using GlVertexArray = GlObject<gl_delete::vertex_array>;
using GlFramebuffer = GlObject<gl_delete::framebuffer>;
using GlRenderbuffer = GlObject<gl_delete::renderbuffer>;
using GlTexture = GlObject<gl_delete::texture>;
using GlShader = GlObject<gl_delete::shader>;
using GlProgram = GlObject<gl_delete::program>;

/// Creates a name with glGen*. (libOSMesa 22.3 exports the bind-to-edit entry points but not
/// the GL 4.5 direct-state-access ones, so rotviz uses the former.)
template <typename Handle>
Handle make_gl_object(PFNGLGENBUFFERSPROC gen) {
  GLuint id = 0;
  gen(1, &id);
  return Handle(id);
}
inline GlBuffer make_buffer() {
  return make_gl_object<GlBuffer>(glGenBuffers);
}
inline GlVertexArray make_vertex_array() {
  return make_gl_object<GlVertexArray>(glGenVertexArrays);
}
inline GlFramebuffer make_framebuffer() {
  return make_gl_object<GlFramebuffer>(glGenFramebuffers);
}
inline GlRenderbuffer make_renderbuffer() {
  return make_gl_object<GlRenderbuffer>(glGenRenderbuffers);
}
inline GlTexture make_texture() {
  return make_gl_object<GlTexture>(glGenTextures);
}

}  // namespace rotviz
