#include "app/viewer/sdl_window.hpp"
#include "output/output_error.hpp"

#include "app/viewer/sdl_library.hpp"

#include <cstdlib>
#include <stdexcept>

namespace rotviz {
namespace {

const char* key_name(SDL_Keycode k) {
  switch (k) {
    case SDLK_SPACE:
      return "Space";
    case SDLK_RETURN:
      return "Enter";
    case SDLK_ESCAPE:
      return "Escape";
    case SDLK_TAB:
      return "Tab";
    case SDLK_BACKSPACE:
      return "Backspace";
    case SDLK_LEFT:
      return "Left";
    case SDLK_RIGHT:
      return "Right";
    case SDLK_UP:
      return "Up";
    case SDLK_DOWN:
      return "Down";
    default:
      return nullptr;
  }
}

}  // namespace

SdlWindow::SdlWindow(const std::string& title, int width, int height) : sdl_(sdl_library()) {
  // The window surface in plain memory (X11 shared memory), not through GLX: a second GL
  // driver in the process beside OSMesa crashes in swrast_dri (design.md, "two GL providers").
  sdl_.SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  const auto unset = [](const char* name) {
    const char* value = std::getenv(name);
    return value == nullptr || *value == '\0';
  };
  if (unset("DISPLAY") && unset("WAYLAND_DISPLAY")) {
    throw OutputError(
        "cannot open a window: no display (DISPLAY and WAYLAND_DISPLAY are unset; use --headless)");
  }
  if (sdl_.Init(SDL_INIT_VIDEO) != 0) {
    throw OutputError(std::string("cannot open a window: ") + sdl_.GetError() +
                      " (use --headless without a display)");
  }
  // When no display opens SDL falls back to a video driver that shows nothing (offscreen, dummy):
  // the viewer would wait for events that never come.
  const char* driver = sdl_.GetCurrentVideoDriver();
  const std::string name = driver != nullptr ? driver : "none";
  if (name == "offscreen" || name == "dummy" || name == "none") {
    sdl_.Quit();
    throw OutputError("cannot open a window: no display (SDL's video driver is '" + name +
                      "'; set DISPLAY, or use --headless)");
  }
  window_ = sdl_.CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                              height, 0);
  if (window_ == nullptr) {
    const std::string error = sdl_.GetError();
    sdl_.Quit();
    throw OutputError("cannot open a window: " + error);
  }
  sdl_.StartTextInput();
}

SdlWindow::~SdlWindow() {
  sdl_.DestroyWindow(window_);
  sdl_.Quit();
}

SdlWindow::Events SdlWindow::wait(UiInput& input, int timeout_ms) {
  input.wheel = 0;
  input.text.clear();
  SDL_Event e;
  // The first event slept for (SDL_WaitEvent blocks on the display's connection), the rest read.
  const bool first = timeout_ms < 0   ? sdl_.WaitEvent(&e) != 0
                     : timeout_ms > 0 ? sdl_.WaitEventTimeout(&e, timeout_ms) != 0
                                      : sdl_.PollEvent(&e) != 0;
  if (!first) return Events::none;
  do {
    switch (e.type) {
      case SDL_QUIT:
        return Events::closed;
      case SDL_MOUSEMOTION:
        input.mouse = Eigen::Vector2d(e.motion.x, e.motion.y);
        break;
      case SDL_MOUSEBUTTONDOWN:
      case SDL_MOUSEBUTTONUP: {
        const int b = e.button.button == SDL_BUTTON_LEFT     ? 0
                      : e.button.button == SDL_BUTTON_RIGHT  ? 1
                      : e.button.button == SDL_BUTTON_MIDDLE ? 2
                                                             : -1;
        if (b >= 0) input.buttons[b] = e.type == SDL_MOUSEBUTTONDOWN;
        break;
      }
      case SDL_MOUSEWHEEL:
        input.wheel += e.wheel.y;
        break;
      case SDL_TEXTINPUT:
        input.text += e.text.text;
        break;
      case SDL_KEYDOWN:
      case SDL_KEYUP:
        if (const char* k = key_name(e.key.keysym.sym)) {
          if (e.type == SDL_KEYDOWN)
            held_.insert(k);
          else
            held_.erase(k);
        }
        input.ctrl = (sdl_.GetModState() & KMOD_CTRL) != 0;
        break;
      default:
        break;
    }
  } while (sdl_.PollEvent(&e));
  input.keys.assign(held_.begin(), held_.end());
  return Events::some;
}

void SdlWindow::present(const Image& image) {
  SDL_Surface* target = sdl_.GetWindowSurface(window_);
  if (target == nullptr) return;
  // RGBA bytes in memory are SDL's ABGR8888 on a little-endian machine (RGBA32 either way).
  SDL_Surface* source = sdl_.CreateRGBSurfaceWithFormatFrom(
      const_cast<std::uint8_t*>(image.rgba.data()), image.width, image.height, 32, image.width * 4,
      SDL_PIXELFORMAT_RGBA32);
  if (source == nullptr) return;
  sdl_.UpperBlit(source, nullptr, target, nullptr);  // SDL_BlitSurface
  sdl_.FreeSurface(source);
  sdl_.UpdateWindowSurface(window_);
}

}  // namespace rotviz
