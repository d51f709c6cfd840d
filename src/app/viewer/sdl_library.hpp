#pragma once
// libSDL2, opened when the viewer opens its window (app/viewer/sdl_window.cpp, its only user)
// instead of linked: linked, it cost every command (convert, list, render, ...) its start-up
// (the dynamic loader mapping SDL2 and the X11, Wayland, ALSA and PulseAudio libraries it links),
// and a headless viewer never calls it. The types and constants are <SDL.h>'s, from libsdl2-dev.
#include <SDL.h>

namespace rotviz {

// Every SDL function the window calls, as X(name without its SDL_ prefix). A call that is not
// here is a link error (SDL is not linked), so the table cannot miss one. SDL_BlitSurface is a
// macro for SDL_UpperBlit.
#define ROTVIZ_SDL_FUNCTIONS(X)     \
  X(CreateRGBSurfaceWithFormatFrom) \
  X(CreateWindow)                   \
  X(DestroyWindow)                  \
  X(FreeSurface)                    \
  X(GetCurrentVideoDriver)          \
  X(GetError)                       \
  X(GetModState)                    \
  X(GetWindowSurface)               \
  X(Init)                           \
  X(PollEvent)                      \
  X(Quit)                           \
  X(SetHint)                        \
  X(StartTextInput)                 \
  X(UpdateWindowSurface)            \
  X(UpperBlit)                      \
  X(WaitEvent)                      \
  X(WaitEventTimeout)

/// The SDL entry points, typed by <SDL.h>'s own declarations: `sdl.Init` is SDL_Init.
struct SdlLibrary {
#define ROTVIZ_SDL_MEMBER(name) decltype(&::SDL_##name) name = nullptr;
  ROTVIZ_SDL_FUNCTIONS(ROTVIZ_SDL_MEMBER)
#undef ROTVIZ_SDL_MEMBER
};

/// The process-wide table, filled from libSDL2-2.0.so.0 at the first call. Throws
/// std::runtime_error, one line naming the library and its Debian package, when the library
/// does not load or lacks a function.
const SdlLibrary& sdl_library();

}  // namespace rotviz
