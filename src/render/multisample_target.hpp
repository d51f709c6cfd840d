#pragma once
// The off-screen multisampled colour + depth target that every frame is drawn into before it is
// resolved into the context's default framebuffer (the caller's pixel buffer).
#include "image/pixel_rect.hpp"
#include "render/gl_object.hpp"

namespace rotviz {

class MultisampleTarget {
 public:
  /// (Re)allocates when the size or sample count changes. Throws RenderError if incomplete.
  void ensure(int width, int height, int samples);
  void bind() const;
  /// Averages the samples of `rect` into the same rectangle of framebuffer 0.
  void resolve_to_default(const PixelRect& rect) const;
  /// Copies the colour and depth samples of `rect` into the same rectangle of `other`, sample
  /// for sample. Precondition: the same size and sample count. Leaves `other` bound.
  void copy_to(const MultisampleTarget& other, const PixelRect& rect) const;

 private:
  GlFramebuffer fbo_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
  int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace rotviz
