#pragma once
// A shared library opened at first use by its soname (dlopen) and the functions resolved from it
// (dlsym): libOSMesa by the first GL context, libcairo by the first PDF, libSDL2 by the viewer's
// window. It is never closed, so that what is resolved from it lives as long as the process.
// Each user resolves every name it calls, then throws its own error with failure(), naming the
// library and its Debian package.
#include <string>

namespace rotviz {

class SharedLibrary {
 public:
  /// Opens `soname`; `what` names it for a user ("the PDF library").
  SharedLibrary(const char* soname, const char* what);
  /// Resolves `name` into `function` (nullptr when the library lacks it, or did not load).
  template <class Function>
  void resolve(Function& function, const char* name) {
    function = reinterpret_cast<Function>(symbol(name));
  }
  /// Counts `name`, found some other way (OSMesaGetProcAddress), as missing.
  void add_missing(const std::string& name);
  /// "" when the library loaded and every name resolved; otherwise one line: "cannot load
  /// WHAT: dlerror()'s message", or "SONAME lacks NAME, NAME, which rotviz calls".
  std::string failure() const;

 private:
  void* symbol(const char* name);

  std::string soname_, what_;
  void* handle_ = nullptr;
  std::string error_, missing_;
};

}  // namespace rotviz
