#pragma once
// Draws Dear ImGui's draw lists with the project's own GL layer (no ImGui backend, no loader):
// the text of figures and, in the viewer, the controls, into whatever framebuffer is bound.
#include "render/gl_object.hpp"
#include "render/shader.hpp"

struct ImDrawData;

namespace rotviz {

class ImguiDraw {
 public:
  ImguiDraw();
  /// Draws `data` over the bound framebuffer of `width` × `height` pixels, blended over its
  /// premultiplied colour; leaves blending, scissor and depth test off.
  void render(const ImDrawData& data, int width, int height);
  /// Covers the bound framebuffer with the RGBA texture `texture` (row 0 at the top).
  void picture(GLuint texture, int width, int height);

 private:
  Shader shader_;
  GlVertexArray vao_;
  GlBuffer vertices_;
  GlBuffer indices_;
  void begin(int width, int height, bool picture);
};

}  // namespace rotviz
