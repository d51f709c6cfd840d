#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 9, item 1).
# Configures build-asan/ (GCC, RelWithDebInfo at -O1 -g1: ASan's recommended optimisation, and
# line tables are all its reports need, and -O2 -g built too slowly on the shared 2-core
# machine: 18 of 99 steps in 16 minutes; every finding fatal), builds it and runs every ctest test there. Leaks inside Mesa are suppressed by
# tools/lsan.supp (see the reason there). Exit status: ctest's (0: every test passed, no finding).
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" \
  -DROTVIZ_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"

# abort_on_error: a finding kills the test (ctest reports it); detect_leaks: LSan at exit;
# print_suppressions=0: the suppressed Mesa leaks are not listed in every test's output.
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Two tests bound resident memory (a GIF's peak against its frame count, a long sequence's RSS
# against its value at frame 100): under ASan they measure its allocator (quarantine, redzones,
# fake stacks for use-after-return), which grows by design (measured: 352 -> 482 MB and 374 ->
# 507 MB; with quarantine_size_mb=0 the second still +16%). They run in the plain build only.
ctest --test-dir build-asan --output-on-failure -j2 \
  -E '^animation\.(gif_memory_does_not_grow_with_frames|long_sequence_stays_flat)$'
