#include "app/viewer/sdl_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace rotviz {
namespace {

// libSDL2's soname in Debian 12's libsdl2-2.0-0 (objdump -p).
constexpr const char* kLibrary = "libSDL2-2.0.so.0";
constexpr const char* kPackage = " (install the Debian package libsdl2-2.0-0, or use --headless)";

// Opens libSDL2 and resolves every function of ROTVIZ_SDL_FUNCTIONS (dlsym). The library is
// never closed: SDL's video subsystem and the X11 connection it opens live as long as the window,
// and the table as long as the process.
SdlLibrary load_sdl() {
  void* library = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    throw std::runtime_error(std::string("cannot load the window library: ") + dlerror() +
                             kPackage);
  }
  SdlLibrary api;
  std::string missing;
#define ROTVIZ_SDL_LOAD(name)                                                    \
  api.name = reinterpret_cast<decltype(api.name)>(dlsym(library, "SDL_" #name)); \
  if (api.name == nullptr) missing += (missing.empty() ? "SDL_" : ", SDL_") + std::string(#name);
  ROTVIZ_SDL_FUNCTIONS(ROTVIZ_SDL_LOAD)
#undef ROTVIZ_SDL_LOAD
  if (!missing.empty()) {
    throw std::runtime_error(std::string(kLibrary) + " lacks " + missing + ", which rotviz calls" +
                             kPackage);
  }
  return api;
}

}  // namespace

const SdlLibrary& sdl_library() {
  // A global by nature: the library is loaded once per process and its entry points are the
  // same for every window. A function-local static: written once, under its thread-safe
  // initialisation, only read after; a failed load throws again at the next attempt.
  static const SdlLibrary api = load_sdl();
  return api;
}

}  // namespace rotviz
