// A library opened with dlopen whose thread-local storage is dynamic, as libLLVM's is when
// libOSMesa is opened at the first GL context: 24 bytes (libLLVM-15's TLS segment is 0x18),
// which glibc 2.36 mallocs at the first access of each thread (__tls_get_addr). Used by
// dlopened_tls_test.cpp.
#include <cstdint>

extern "C" std::uintptr_t rotviz_tls_block() {
  static thread_local std::uintptr_t block[3];
  return reinterpret_cast<std::uintptr_t>(&block[0]);
}
