#include "output/cairo_library.hpp"

#include "output/output_error.hpp"
#include "render/shared_library.hpp"

#include <string>

namespace rotviz {
namespace {

// libcairo's soname in Debian 12's libcairo2 (objdump -p).
constexpr const char* kLibrary = "libcairo.so.2";
constexpr const char* kPackage = " (install the Debian package libcairo2)";

// Opens libcairo and resolves every function of ROTVIZ_CAIRO_FUNCTIONS (render/shared_library).
// cairo links the same libfreetype.so.6 as rotviz, so the FT_Face of output/font_face.hpp is one it
// can use.
CairoLibrary load_cairo() {
  SharedLibrary library(kLibrary, "the PDF library");
  CairoLibrary api;
#define ROTVIZ_CAIRO_LOAD(name) library.resolve(api.name, "cairo_" #name);
  ROTVIZ_CAIRO_FUNCTIONS(ROTVIZ_CAIRO_LOAD)
#undef ROTVIZ_CAIRO_LOAD
  if (const std::string failure = library.failure(); !failure.empty()) {
    throw OutputError(failure + kPackage);
  }
  return api;
}

}  // namespace

const CairoLibrary& cairo_library() {
  // A global by nature: the library is loaded once per process and its entry points are the
  // same for every PDF (gallery writes one per preset). A function-local static: written once,
  // under its thread-safe initialisation, only read after; a failed load throws again at the next
  // attempt.
  static const CairoLibrary api = load_cairo();
  return api;
}

}  // namespace rotviz
