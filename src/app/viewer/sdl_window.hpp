#pragma once
// The viewer's window (SDL2): shows the viewer's pixels as they are, with no GL of its own, and
// turns SDL's events into UiInput. Built only where libsdl2-dev was found; libSDL2 itself is
// opened by the first window (app/viewer/sdl_library.hpp).
#include "app/viewer/viewer.hpp"
#include "image/image.hpp"

#include <set>
#include <string>

struct SDL_Window;

namespace rotviz {

struct SdlLibrary;

class SdlWindow {
 public:
  /// Opens a window; throws std::runtime_error with SDL's message (e.g. no display), or naming
  /// libSDL2 when it cannot be loaded.
  SdlWindow(const std::string& title, int width, int height);
  ~SdlWindow();
  SdlWindow(const SdlWindow&) = delete;
  SdlWindow& operator=(const SdlWindow&) = delete;

  /// What wait() saw.
  enum class Events { none, some, closed };
  /// Sleeps until an event comes or `timeout_ms` pass (< 0: without end; 0: only what is
  /// pending), then reads every pending event into `input`: `none` when the time ran out with
  /// none, `closed` once the window was closed.
  Events wait(UiInput& input, int timeout_ms);
  /// Copies `image` (RGBA8, its size) to the window.
  void present(const Image& image);

 private:
  const SdlLibrary& sdl_;
  SDL_Window* window_ = nullptr;
  std::set<std::string> held_;
};

}  // namespace rotviz
