// A stand-in libOSMesa.so.8 for cli_test.py's gl_library_errors: the OSMesa entry points that
// rotviz resolves, and a get-proc-address that gives every GL function but glBlitFramebuffer
// and glDrawElementsBaseVertex. rotviz must refuse it at Context creation, naming those two,
// before it calls anything here (so no function does any work).
#include <cstring>

namespace {
void any_function() {}
}  // namespace

extern "C" {
void* OSMesaCreateContextAttribs(const int*, void*) {
  return nullptr;
}
unsigned char OSMesaMakeCurrent(void*, void*, unsigned, int, int) {
  return 0;
}
void OSMesaPixelStore(int, int) {}
void OSMesaGetIntegerv(int, int*) {}
void OSMesaDestroyContext(void*) {}
using Proc = void (*)();
Proc OSMesaGetProcAddress(const char* name) {
  const bool missing = std::strcmp(name, "glBlitFramebuffer") == 0 ||
                       std::strcmp(name, "glDrawElementsBaseVertex") == 0;
  return missing ? nullptr : any_function;
}
}
