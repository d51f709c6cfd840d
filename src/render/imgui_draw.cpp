#include "render/imgui_draw.hpp"

#include <imgui.h>

#include <cstddef>
#include <cstdint>

namespace rotviz {

ImguiDraw::ImguiDraw()
    : shader_("text.vert", "text.frag"),
      vao_(make_vertex_array()),
      vertices_(make_buffer()),
      indices_(make_buffer()) {
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());  // recorded in the vertex array
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert),
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert),
                        reinterpret_cast<const void*>(offsetof(ImDrawVert, col)));
  glBindVertexArray(0);
}

void ImguiDraw::begin(int width, int height, bool picture) {
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  glUseProgram(shader_.id());
  glUniform2f(shader_.uniform("u_size"), static_cast<float>(width), static_cast<float>(height));
  glUniform1i(shader_.uniform("u_atlas"), 0);
  glUniform1i(shader_.uniform("u_image"), picture ? 1 : 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
}

void ImguiDraw::picture(GLuint texture, int width, int height) {
  begin(width, height, true);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const ImDrawVert quad[4] = {{ImVec2(0, 0), ImVec2(0, 0), 0xFFFFFFFF},
                              {ImVec2(w, 0), ImVec2(1, 0), 0xFFFFFFFF},
                              {ImVec2(w, h), ImVec2(1, 1), 0xFFFFFFFF},
                              {ImVec2(0, h), ImVec2(0, 1), 0xFFFFFFFF}};
  const ImDrawIdx corners[6] = {0, 1, 2, 0, 2, 3};
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof corners, corners, GL_STREAM_DRAW);
  glScissor(0, 0, width, height);
  glBindTexture(GL_TEXTURE_2D, texture);
  glDrawElements(GL_TRIANGLES, 6, sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                 nullptr);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

void ImguiDraw::render(const ImDrawData& data, int width, int height) {
  if (data.CmdListsCount == 0) return;
  begin(width, height, false);
  static_assert(sizeof(ImDrawIdx) == 2 || sizeof(ImDrawIdx) == 4);
  const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.VtxBuffer.Size) * sizeof(ImDrawVert),
                 list.VtxBuffer.Data, GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(list.IdxBuffer.Size) * sizeof(ImDrawIdx),
                 list.IdxBuffer.Data, GL_STREAM_DRAW);
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback != nullptr) continue;  // rotviz's lists have none
      // ImGui's clip rectangle is in pixels from the top left; GL's scissor from the bottom left.
      const int x0 = static_cast<int>(cmd.ClipRect.x), y0 = static_cast<int>(cmd.ClipRect.y);
      const int x1 = static_cast<int>(cmd.ClipRect.z + 0.999f);
      const int y1 = static_cast<int>(cmd.ClipRect.w + 0.999f);
      if (x1 <= x0 || y1 <= y0) continue;
      glScissor(x0, height - y1, x1 - x0, y1 - y0);
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
      glDrawElementsBaseVertex(
          GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), index_type,
          reinterpret_cast<const void*>(static_cast<std::size_t>(cmd.IdxOffset) * sizeof(ImDrawIdx)),
          static_cast<GLint>(cmd.VtxOffset));
    }
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

}  // namespace rotviz
