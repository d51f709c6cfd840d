#pragma once
// An off-screen OpenGL 4.5 core context (OSMesa, llvmpipe) whose default framebuffer is a
// caller-owned RGBA8 buffer. The only place in rotviz that knows about OSMesa.
#include <cstdint>
#include <memory>
#include <string>

namespace rotviz {

class Context {
 public:
  /// Creates the context and makes it current with an internal 1×1 buffer.
  /// Throws RenderError when OSMesa cannot give a 4.5 core context.
  Context();
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Makes this context current in the calling thread again (with its internal 1×1 buffer): a
  /// context kept for a whole process (the Python module's) and used from several threads, or
  /// after another context was current, as OSMesa's current context is per thread.
  void make_current();
  /// Makes `rgba` (width × height × 4 bytes, row 0 at the top) the default framebuffer.
  /// The buffer must outlive its use; glFinish() writes the rendered pixels into it.
  void bind_default_framebuffer(std::uint8_t* rgba, int width, int height);
  /// How many binds there have been. OSMesa (its gallium frontend, Mesa 22) renders into a colour
  /// buffer of its own, one for each size, and only copies it into the caller's buffer at
  /// glFinish: it keeps what was drawn across binds of the same size, whatever buffer each gives.
  /// So a caller that binds, draws and finds the count unchanged at its next frame knows that the
  /// default framebuffer still holds its drawing (Renderer's dirty region).
  std::uint64_t binds() const { return binds_; }

  /// The largest width or height the driver accepts for a framebuffer.
  int max_size() const { return max_size_; }
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;   // GL_VERSION

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int max_size_ = 0;
  std::uint64_t binds_ = 0;
};

}  // namespace rotviz
