#pragma once
// The process's heap on transparent huge pages. llvmpipe zero-fills its multisample buffers
// (66 MB at 1920x1080 with 4x MSAA) and the kernel faults them in 4 KiB at a time: 60% of the
// time of one figure went to those ~30,000 page faults and the zeroing. Debian's kernel gives
// huge pages only to memory advised MADV_HUGEPAGE (transparent_hugepage=madvise).

namespace rotviz {

/// Makes malloc take the main thread's blocks (Mesa's buffers, frames) from one heap that is
/// never returned to the kernel (M_MMAP_MAX 0, no trimming), reserves kHugeHeapReserve of it up
/// front and advises it MADV_HUGEPAGE, so large blocks are faulted in 2 MiB at a time and reused
/// from frame to frame. Other threads (the PNG encoders, llvmpipe's) keep glibc's own arenas.
/// Best effort: where the options or the advice are not honoured (another allocator under a
/// sanitizer or valgrind, an address-space limit, THP disabled) nothing changes but speed.
/// Call first in main, before any thread starts. Returns whether the heap was set up.
bool keep_heap_on_huge_pages();

}  // namespace rotviz
