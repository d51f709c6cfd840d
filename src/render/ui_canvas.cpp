#include "render/ui_canvas.hpp"

#include "render/gl_object.hpp"
#include "render/imgui_draw.hpp"

namespace rotviz {

struct UiCanvas::Gpu {
  ImguiDraw draw;
  GlTexture picture = make_texture();
};

UiCanvas::UiCanvas(Context& context) : context_(context), gpu_(std::make_unique<Gpu>()) {}
UiCanvas::~UiCanvas() = default;

void UiCanvas::draw(const ImDrawData& data, Image& image) {
  glBindTexture(GL_TEXTURE_2D, gpu_->picture.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // one texel a pixel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  context_.bind_default_framebuffer(image.rgba.data(), image.width, image.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gpu_->draw.picture(gpu_->picture.id(), image.width, image.height);
  gpu_->draw.render(data, image.width, image.height);
  glFinish();
}

}  // namespace rotviz
