#include "render/shader.hpp"

#include "render/render_error.hpp"
#include "render/shader_sources.hpp"

#include <string>

namespace rotviz {
namespace {

std::string_view find_source(std::string_view name) {
  for (const EmbeddedFile& f : shader_sources()) {
    if (f.name == name) return f.bytes;
  }
  throw RenderError("no embedded shader named '" + std::string(name) + "'");
}

GlShader compile(GLenum stage, std::string_view name) {
  const std::string_view source = find_source(name);
  GlShader shader(glCreateShader(stage));
  const char* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader.id(), 1, &text, &length);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(shader.id(), sizeof log, nullptr, log);
    throw RenderError("shader " + std::string(name) + " does not compile: " + log);
  }
  return shader;
}

}  // namespace

Shader::Shader(std::string_view vertex_name, std::string_view fragment_name)
    : program_(glCreateProgram()) {
  const GlShader vs = compile(GL_VERTEX_SHADER, vertex_name);
  const GlShader fs = compile(GL_FRAGMENT_SHADER, fragment_name);
  glAttachShader(program_.id(), vs.id());
  glAttachShader(program_.id(), fs.id());
  glLinkProgram(program_.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(program_.id(), sizeof log, nullptr, log);
    throw RenderError("shaders " + std::string(vertex_name) + " + " + std::string(fragment_name) +
                      " do not link: " + log);
  }
  glDetachShader(program_.id(), vs.id());
  glDetachShader(program_.id(), fs.id());
}

GLint Shader::uniform(const char* name) const { return glGetUniformLocation(program_.id(), name); }

}  // namespace rotviz
