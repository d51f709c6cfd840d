#include "app/process/huge_pages.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace rotviz {
namespace {

// Address space reserved for the heap at start-up; untouched pages cost nothing.
constexpr std::size_t kHugeHeapReserve = std::size_t{512} << 20;
constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
// glibc's DEFAULT_MMAP_MAX, and the largest mmap threshold it accepts (HEAP_MAX_SIZE / 2).
constexpr int kDefaultMmapMax = 65536;
constexpr int kLargestMmapThreshold = 32 << 20;

}  // namespace

bool keep_heap_on_huge_pages() {
  if (mallopt(M_MMAP_MAX, 0) != 1) return false;
  void* block = std::malloc(kHugeHeapReserve);
  // The block must have come from the main arena's heap: another allocator (valgrind's) may
  // accept mallopt and still map it apart, and mallinfo2 then knows nothing of it.
  if (block == nullptr || mallinfo2().arena < kHugeHeapReserve) {
    std::free(block);
    // An address-space limit, or another allocator: blocks may come from mappings again, those
    // up to 32 MiB from the heap (the mallopt above froze glibc's dynamic threshold).
    mallopt(M_MMAP_MAX, kDefaultMmapMax);
    mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold);
    return false;
  }
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kHugeHeapReserve * 2));
  mallopt(M_TOP_PAD, 64 << 20);
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + kHugeHeapReserve) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);  // stays in the heap, advised, for the blocks to come
  return true;
}

}  // namespace rotviz
