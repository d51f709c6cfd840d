#include "app/huge_pages.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace rotviz {
namespace {

// Address space reserved for the heap at start-up; untouched pages cost nothing.
constexpr std::size_t kHugeHeapReserve = std::size_t{512} << 20;
constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
constexpr int kDefaultMmapMax = 65536;  // glibc's DEFAULT_MMAP_MAX

}  // namespace

bool keep_heap_on_huge_pages() {
  if (mallopt(M_MMAP_MAX, 0) != 1) return false;
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kHugeHeapReserve * 2));
  mallopt(M_TOP_PAD, 64 << 20);
  void* block = std::malloc(kHugeHeapReserve);
  if (block == nullptr) {  // an address-space limit: blocks may come from mappings again
    mallopt(M_MMAP_MAX, kDefaultMmapMax);
    return false;
  }
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + kHugeHeapReserve) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);  // stays in the heap, advised, for the blocks to come
  return true;
}

}  // namespace rotviz
