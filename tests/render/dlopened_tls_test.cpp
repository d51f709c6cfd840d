// LeakSanitizer at exit with a dlopened library's dynamic TLS block placed where GCC 12's runtime
// misreads it (docs/hardening.md, "The ASan crash of 2026-12-17"). The runtime records each
// dynamic TLS block from __tls_get_addr; for a block that starts 16 bytes past a page boundary
// it takes the 16 bytes before it as glibc 2.19-2.24's {size, start} header. glibc 2.36 mallocs
// the block with no header, so there it reads ASan's own chunk header, and the leak check's
// tracer scans from a small address and faults ("Tracer caught signal 11") unless
// tools/sanitize.sh turns the recording off (intercept_tls_get_addr=0).
//
// Usage: dlopened_tls_test MODULE.so. Exit 0: the block was placed there and the process ended
// cleanly (the crash, under ASan, is an abort at exit); 1: it could not be placed; 77 (skip):
// not built with ASan, whose allocator is what places the block.
#include <dlfcn.h>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

// ASan's allocator serves a 24-byte request from its 48-byte size class (a 16-byte chunk header,
// then the block), one chunk after the other from a page-aligned region: a block is 16 bytes past
// a page boundary when its chunk starts on one, 1 chunk in 256 (4096 / gcd(48, 4096) = 256).
constexpr std::uintptr_t kPage = 4096, kHeader = 16, kChunk = 48, kBlock = 24;
constexpr int kMaxProbes = 4 * 256;

}  // namespace

int main(int argc, char** argv) {
#if !defined(__SANITIZE_ADDRESS__)
  (void)argc;
  (void)argv;
  std::puts("skipped: only an ASan build places the block (tools/sanitize.sh)");
  return 77;
#else
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s MODULE.so\n", argv[0]);
    return 2;
  }
  void* module = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) {
    std::fprintf(stderr, "cannot load %s: %s\n", argv[1], dlerror());
    return 2;
  }
  auto tls_block = reinterpret_cast<std::uintptr_t (*)()>(dlsym(module, "rotviz_tls_block"));
  if (tls_block == nullptr) {
    std::fprintf(stderr, "%s lacks rotviz_tls_block\n", argv[1]);
    return 2;
  }
  // Allocate (and free: quarantined, not reused) blocks of the same size until the next chunk
  // starts on a page boundary; glibc's malloc of the TLS block at the first access then takes it.
  for (int i = 0; i < kMaxProbes; ++i) {
    void* probe = std::malloc(kBlock);
    const std::uintptr_t next = reinterpret_cast<std::uintptr_t>(probe) + kChunk;
    std::free(probe);
    if (next % kPage == kHeader) break;
  }
  const std::uintptr_t block = tls_block();
  if (block % kPage != kHeader) {
    std::fprintf(stderr, "the TLS block is at %#lx, not 16 bytes past a page boundary\n",
                 static_cast<unsigned long>(block));
    return 1;
  }
  std::printf("TLS block at %#lx; the leak check at exit follows\n",
              static_cast<unsigned long>(block));
  return 0;
#endif
}
