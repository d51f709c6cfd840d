#include "render/context.hpp"

#include "render/gl.hpp"
#include "render/render_error.hpp"
#include "render/shared_library.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace rotviz {
namespace {

// libOSMesa's soname in Debian 12's libosmesa6 (objdump -p). Opened at the first Context, not
// linked: see render/gl.hpp for what that saves the commands that never render.
constexpr const char* kLibrary = "libOSMesa.so.8";

// The OSMesa entry points rotviz calls, typed by <GL/osmesa.h>'s own declarations.
struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaPixelStore) pixel_store = nullptr;
  decltype(&::OSMesaGetIntegerv) get_integerv = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
};

// Opens libOSMesa and resolves the OSMesa functions (render/shared_library) and every GL
// function of render/gl.hpp (OSMesaGetProcAddress). The GL pointers and llvmpipe's threads live
// as long as the process.
OsMesa load_osmesa() {
  SharedLibrary library(kLibrary, "the OpenGL library");
  OsMesa api;
  library.resolve(api.create_context_attribs, "OSMesaCreateContextAttribs");
  library.resolve(api.make_current, "OSMesaMakeCurrent");
  library.resolve(api.pixel_store, "OSMesaPixelStore");
  library.resolve(api.get_integerv, "OSMesaGetIntegerv");
  library.resolve(api.destroy_context, "OSMesaDestroyContext");
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
  library.resolve(get_proc_address, "OSMesaGetProcAddress");
  if (get_proc_address != nullptr) {
    for (const std::string& name : load_gl_functions(get_proc_address)) library.add_missing(name);
  }
  if (const std::string failure = library.failure(); !failure.empty()) {
    throw RenderError(failure + " (install the Debian package libosmesa6)");
  }
  return api;
}

// The library, loaded once per process by the first Context (a function-local static:
// thread-safe, and a failed load throws again at the next attempt).
const OsMesa& osmesa() {
  static const OsMesa api = load_osmesa();
  return api;
}

}  // namespace

struct Context::Impl {
  OSMesaContext ctx = nullptr;
  std::uint8_t dummy[4] = {0, 0, 0, 0};
};

Context::Context() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  impl_->ctx = osmesa().create_context_attribs(attribs, nullptr);
  if (!impl_->ctx) {
    throw RenderError(
        "OSMesa could not create an OpenGL 4.5 core context (is libosmesa6 installed?)");
  }
  bind_default_framebuffer(impl_->dummy, 1, 1);
  osmesa().pixel_store(OSMESA_Y_UP, 0);  // row 0 of the caller's buffer is the top of the image
  int max_w = 0;
  int max_h = 0;
  osmesa().get_integerv(OSMESA_MAX_WIDTH, &max_w);
  osmesa().get_integerv(OSMESA_MAX_HEIGHT, &max_h);
  GLint max_rb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  max_size_ = std::min({max_w, max_h, static_cast<int>(max_rb)});
}

Context::~Context() {
  if (impl_->ctx) osmesa().destroy_context(impl_->ctx);
}

void Context::make_current() {
  bind_default_framebuffer(impl_->dummy, 1, 1);
}

void Context::bind_default_framebuffer(std::uint8_t* rgba, int width, int height) {
  ++binds_;
  if (!osmesa().make_current(impl_->ctx, rgba, GL_UNSIGNED_BYTE, width, height)) {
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
