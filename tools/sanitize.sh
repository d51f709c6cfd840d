#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 9, item 1).
# Configures build-asan/ (GCC, RelWithDebInfo at -O1 -g1: ASan's recommended optimisation, and
# line tables are all its reports need, and -O2 -g built too slowly on the shared 2-core
# machine: 18 of 99 steps in 16 minutes; every finding fatal), builds only the programs the tests
# run (target rotviz_test_programs, with ccache when installed) and runs every ctest test there but
# the few named below. Leaks inside Mesa are suppressed by tools/lsan.supp (see the reason there).
# Exit status: ctest's (0: every test passed, no finding). Stage times: docs/hardening.md.
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
export CCACHE_BASEDIR="$PWD"  # paths relative to the checkout: another clone hits the same cache
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" \
  -DROTVIZ_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)" --target rotviz_test_programs

# abort_on_error: a finding kills the test (ctest reports it); detect_leaks: LSan at exit;
# print_suppressions=0: the suppressed Mesa leaks are not listed in every test's output.
# intercept_tls_get_addr=0: GCC 12's runtime (and clang 14's) records each dynamic TLS block from
# __tls_get_addr with a guess made for glibc 2.19-2.24: a block 16 bytes past a page boundary is
# taken to have a {size, start} header before it. glibc 2.36 mallocs the block with no header, so
# when libLLVM's 24-byte block of the main thread lands there (1 chunk in 256 of its size class,
# decided by how many allocations came before) LSan reads ASan's own chunk header as the range
# and its tracer faults at exit ("Tracer caught signal 11: addr=0x1738", docs/hardening.md). Off,
# no block is recorded: a recorded block only adds roots, so no leak report can be lost.
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Two tests bound resident memory (a GIF's peak against its frame count, a long sequence's RSS
# against its value at frame 100): under ASan they measure its allocator (quarantine, redzones,
# fake stacks for use-after-return), which grows by design (measured: 352 -> 482 MB and 374 ->
# 507 MB; with quarantine_size_mb=0 the second still +16%). They run in the plain build only.
# The package tests install the tree, build the .deb with cpack and unpack it with dpkg: tools
# that are not instrumented, run on a 120 MB instrumented binary whose commands (--help,
# --version, the completion) the cli tests already run under the sanitizers. They too run in
# the plain build only, and so the man page and completion (target rotviz_docs) are not built.
# docs.first_command_leaves_a_clean_clone builds a plain rotviz of its own in a fresh clone and
# runs that: nothing in it is instrumented, so it too runs in the plain stage only.
# reproducible.renders_are_what_the_binary_makes checks the repository's renders/ against the
# binary (the gallery's stills at 1920x1080): a fact about the committed files, which the plain
# stage establishes; the same rendering paths run under the sanitizers in gallery.* and vector.*.
# The Python suites (python.*) load the module into Debian's uninstrumented interpreter, where an
# instrumented shared object needs libasan preloaded into python itself; they run in the plain
# stage, and the module's own C++ (the array conversions) runs here in PythonArrays.* (gtest).
# docs.examples.pytest runs pytest with the module's plugin, in the plain stage for the same reason.
ctest --test-dir build-asan --output-on-failure -j2 \
  -E '^(python\..*|animation\.(gif_memory_does_not_grow_with_frames|long_sequence_stays_flat)|package\..*|docs\.first_command_leaves_a_clean_clone|docs\.examples\.pytest|reproducible\.renders_are_what_the_binary_makes)$'
