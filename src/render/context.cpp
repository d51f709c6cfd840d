#include "render/context.hpp"

#include "render/render_error.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace rotviz {

struct Context::Impl {
  OSMesaContext ctx = nullptr;
  std::uint8_t dummy[4] = {0, 0, 0, 0};
};

Context::Context() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                         0,                   OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE,      OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                         4,                   OSMESA_CONTEXT_MINOR_VERSION,
                         5,                   0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) {
    throw RenderError("OSMesa could not create an OpenGL 4.5 core context (is libosmesa6 installed?)");
  }
  bind_default_framebuffer(impl_->dummy, 1, 1);
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the caller's buffer is the top of the image
  int max_w = 0;
  int max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  GLint max_rb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  max_size_ = std::min({max_w, max_h, static_cast<int>(max_rb)});
}

Context::~Context() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void Context::bind_default_framebuffer(std::uint8_t* rgba, int width, int height) {
  if (!OSMesaMakeCurrent(impl_->ctx, rgba, GL_UNSIGNED_BYTE, width, height)) {
    throw RenderError("OSMesa could not bind a " + std::to_string(width) + "x" +
                      std::to_string(height) + " framebuffer");
  }
}

std::string Context::renderer() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

std::string Context::version() const {
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

}  // namespace rotviz
