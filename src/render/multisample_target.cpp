#include "render/multisample_target.hpp"

#include "render/render_error.hpp"

#include <cassert>
#include <string>

namespace rotviz {

void MultisampleTarget::ensure(int width, int height, int samples) {
  if (fbo_.id() != 0 && width == width_ && height == height_ && samples == samples_) return;
  fbo_ = make_framebuffer();
  color_ = make_renderbuffer();
  depth_ = make_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, color_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    fbo_.reset();
    throw RenderError("cannot allocate a " + std::to_string(width) + "x" + std::to_string(height) +
                      " framebuffer with " + std::to_string(samples) + " samples");
  }
  width_ = width;
  height_ = height;
  samples_ = samples;
}

void MultisampleTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, width_, height_);
}

void MultisampleTarget::resolve_to_default(const PixelRect& r) const {
  if (r.width <= 0 || r.height <= 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(r.x, r.y, r.x + r.width, r.y + r.height, r.x, r.y, r.x + r.width,
                    r.y + r.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void MultisampleTarget::copy_to(const MultisampleTarget& other, const PixelRect& r) const {
  assert(width_ == other.width_ && height_ == other.height_ && samples_ == other.samples_ &&
         "a multisample copy needs the same size and sample count");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, other.fbo_.id());
  if (r.width > 0 && r.height > 0) {
    // Multisample to multisample, same rectangle: samples are copied, not resolved.
    glBlitFramebuffer(r.x, r.y, r.x + r.width, r.y + r.height, r.x, r.y, r.x + r.width,
                      r.y + r.height, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  }
  other.bind();
}

}  // namespace rotviz
