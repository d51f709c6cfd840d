#include "render/shared_library.hpp"

#include <dlfcn.h>

namespace rotviz {

SharedLibrary::SharedLibrary(const char* soname, const char* what)
    : soname_(soname), what_(what), handle_(dlopen(soname, RTLD_NOW | RTLD_LOCAL)) {
  if (handle_ == nullptr) error_ = dlerror();
}

void* SharedLibrary::symbol(const char* name) {
  void* found = handle_ != nullptr ? dlsym(handle_, name) : nullptr;
  if (found == nullptr) add_missing(name);
  return found;
}

void SharedLibrary::add_missing(const std::string& name) {
  missing_ += (missing_.empty() ? "" : ", ") + name;
}

std::string SharedLibrary::failure() const {
  if (handle_ == nullptr) return "cannot load " + what_ + ": " + error_;
  if (!missing_.empty()) return soname_ + " lacks " + missing_ + ", which rotviz calls";
  return "";
}

}  // namespace rotviz
