// keep_heap_on_huge_pages: after it, a large block comes from the heap (not a mapping of its own
// that would be faulted in and returned to the kernel every frame), on transparent huge pages.
// Its own process: the call changes malloc for the rest of the run.
#include "app/process/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace rotviz {
namespace {

struct Mapping {
  std::string name;                // "[heap]", a file, or "" for anonymous memory
  long anon_huge_kib = -1;         // AnonHugePages of the mapping
};

// The /proc/self/smaps entry of the mapping that holds `p`.
Mapping mapping_of(const void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  Mapping m;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      if (inside) break;
      inside = lo <= a && a < hi;
      if (inside) {
        std::string perms, offset, dev, inode;
        head >> perms >> offset >> dev >> inode;
        std::getline(head >> std::ws, m.name);
      }
    } else if (inside && line.rfind("AnonHugePages:", 0) == 0) {
      m.anon_huge_kib = std::stol(line.substr(14));
    }
  }
  return m;
}

bool transparent_huge_pages_available() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(f, modes);
  return !modes.empty() && modes.find("[never]") == std::string::npos;
}

TEST(HugePages, LargeBlocksComeFromTheHeapOnHugePages) {
  if (!keep_heap_on_huge_pages()) {
    GTEST_SKIP() << "no heap on huge pages here (another allocator, or an address-space limit)";
  }
  constexpr std::size_t kBlock = std::size_t{64} << 20;  // an MSAA buffer's size
  auto* block = static_cast<unsigned char*>(std::malloc(kBlock));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBlock);  // fault it in
  const Mapping m = mapping_of(block + kBlock / 2);  // the advice begins at a 2 MiB boundary
  EXPECT_EQ(m.name, "[heap]") << "a block of 64 MiB got a mapping of its own";
  if (!transparent_huge_pages_available()) {
    std::free(block);
    GTEST_SKIP() << "transparent huge pages are disabled on this kernel";
  }
  // All but the unaligned 2 MiB at each end, allowing for a kernel short of huge pages.
  EXPECT_GE(m.anon_huge_kib, 32 << 10) << "AnonHugePages of the heap, KiB";
  std::free(block);
}

}  // namespace
}  // namespace rotviz
