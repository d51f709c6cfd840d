#include "render/ui_canvas.hpp"

namespace rotviz {

void UiCanvas::draw(const ImDrawData& data, Image& image) {
  glBindTexture(GL_TEXTURE_2D, picture_.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // one texel a pixel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  context_.bind_default_framebuffer(image.rgba.data(), image.width, image.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  draw_.picture(picture_.id(), image.width, image.height);
  draw_.render(data, image.width, image.height);
  glFinish();
}

}  // namespace rotviz
