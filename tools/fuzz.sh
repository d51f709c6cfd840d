#!/usr/bin/env bash
# Builds the libFuzzer targets (build-fuzz/, clang-14, ASan + UBSan, docs/hardening.md) and
# fuzzes one of them:
#   tools/fuzz.sh TARGET SECONDS    TARGET: scene_json, set_assignment, convert_line, png_reader,
#                                   view_script, png_record, manifest, log_reader
# It starts from the committed corpus fuzz/corpus/TARGET/, keeps new inputs in
# build-fuzz/corpus/TARGET/, writes crashers as build-fuzz/crash-*, and at the end merges
# (-merge=1) into fuzz/corpus/TARGET/ only the new inputs that add coverage.
# One job on one core: the machine is shared.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: tools/fuzz.sh TARGET SECONDS}
seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS}

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_COMPILER=clang++-14 -DROTVIZ_FUZZ=ON -DROTVIZ_BUILD_TESTS=OFF \
  -DROTVIZ_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j2 --target "fuzz_$target"

committed=fuzz/corpus/$target
work=build-fuzz/corpus/$target
mkdir -p "$work"
# Scene files, PNGs, figure records and manifests need room to grow; a --set or convert line
# is short.
case $target in
  scene_json | png_reader | png_record | manifest | log_reader) max_len=16384 ;;
  *) max_len=1024 ;;
esac
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
"build-fuzz/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/ "$work" "$committed"

# Keep every committed input (the seeds exercise libpng paths that, uninstrumented, count no
# coverage) and add only the new inputs that reach features the corpus does not.
"build-fuzz/fuzz/fuzz_$target" -merge=1 -max_len="$max_len" "$committed" "$work"
echo "fuzz: $committed holds $(ls "$committed" | wc -l) inputs ($(du -sh "$committed" | cut -f1))"
