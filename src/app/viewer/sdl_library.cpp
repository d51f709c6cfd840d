#include "app/viewer/sdl_library.hpp"
#include "output/output_error.hpp"

#include "render/shared_library.hpp"

#include <stdexcept>
#include <string>

namespace rotviz {
namespace {

// libSDL2's soname in Debian 12's libsdl2-2.0-0 (objdump -p).
constexpr const char* kLibrary = "libSDL2-2.0.so.0";
constexpr const char* kPackage = " (install the Debian package libsdl2-2.0-0, or use --headless)";

// Opens libSDL2 and resolves every function of ROTVIZ_SDL_FUNCTIONS (render/shared_library). SDL's
// video subsystem and the X11 connection it opens live as long as the window, the table as long
// as the process.
SdlLibrary load_sdl() {
  SharedLibrary library(kLibrary, "the window library");
  SdlLibrary api;
#define ROTVIZ_SDL_LOAD(name) library.resolve(api.name, "SDL_" #name);
  ROTVIZ_SDL_FUNCTIONS(ROTVIZ_SDL_LOAD)
#undef ROTVIZ_SDL_LOAD
  if (const std::string failure = library.failure(); !failure.empty()) {
    throw OutputError(failure + kPackage);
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
