// A stand-in libSDL2-2.0.so.0 for cli_test.py's window_library_errors: every function that
// rotviz resolves (src/app/viewer/sdl_library.hpp) but SDL_CreateWindow and SDL_PollEvent.
// rotviz must refuse it when the viewer opens its window, naming those two, before it calls
// anything here (so no function takes arguments or does any work).
extern "C" {
void SDL_CreateRGBSurfaceWithFormatFrom() {}
void SDL_DestroyWindow() {}
void SDL_FreeSurface() {}
void SDL_GetCurrentVideoDriver() {}
void SDL_GetError() {}
void SDL_GetModState() {}
void SDL_GetWindowSurface() {}
void SDL_Init() {}
void SDL_Quit() {}
void SDL_SetHint() {}
void SDL_StartTextInput() {}
void SDL_UpdateWindowSurface() {}
void SDL_UpperBlit() {}
void SDL_WaitEvent() {}
void SDL_WaitEventTimeout() {}
}
