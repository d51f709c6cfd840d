#pragma once
// A shared library opened at first use by its soname (dlopen) and the functions resolved from it
// (dlsym): libOSMesa by the first GL context, libcairo by the first PDF, libSDL2 by the viewer's
// window. It is never closed, so that what is resolved from it lives as long as the process.
// Each user throws its own error from loaded(), error() and missing(), naming the library and
// its Debian package.
#include <string>

namespace rotviz {

class SharedLibrary {
 public:
  explicit SharedLibrary(const char* soname);
  bool loaded() const { return handle_ != nullptr; }
  /// dlerror()'s message when the library did not load.
  const std::string& error() const { return error_; }
  /// Resolves `name` into `function` (nullptr when the library lacks it, or did not load).
  template <class Function>
  void resolve(Function& function, const char* name) {
    function = reinterpret_cast<Function>(symbol(name));
  }
  /// The names that resolve() did not find, separated by ", " ("" when none).
  const std::string& missing() const { return missing_; }

 private:
  void* symbol(const char* name);

  void* handle_ = nullptr;
  std::string error_, missing_;
};

}  // namespace rotviz
