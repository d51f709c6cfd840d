#!/usr/bin/env bash
# valgrind memcheck of one `rotviz render` and one `rotviz convert` (docs/hardening.md): any
# invalid read or write, use of uninitialised memory or definite leak fails (exit 1). valgrind
# itself exits 99 on a finding, apart from rotviz's own status (convert exits 1 for bad lines).
# Mesa's own findings are suppressed by tools/valgrind.supp, each entry with its reason.
# Usage: tools/memcheck.sh [path/to/rotviz]   (default build/rotviz)
set -uo pipefail
cd "$(dirname "$0")/.."
rotviz=${1:-build/rotviz}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

memcheck=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full
          --errors-for-leak-kinds=definite --show-leak-kinds=definite --track-origins=yes
          --suppressions=tools/valgrind.supp --quiet)

failed=0
echo "memcheck: rotviz render"
LP_NUM_THREADS=0 "${memcheck[@]}" "$rotviz" render rotating-frame --size 160x90 -q \
  -o "$out/frame.png"
[[ $? -eq 0 && -s $out/frame.png ]] || failed=1
echo "memcheck: rotviz convert"
# Two good lines and two bad ones (exit status 1 from rotviz, one output line each).
printf '%s\n' '{"id": 1, "quat": [0.9, 0.1, -0.3, 0.2]}' '{"matrix": [[1,0,0],[0,1,0],[0,0,2]]}' \
  '{"euler": {"seq": "XYZ", "angles": [0.3, 1.5707963267948966, 0.2]}}' '{"rotvec": [0.1' |
  "${memcheck[@]}" "$rotviz" convert --to matrix,quat,rotvec,axis-angle,euler:ZYZ,euler:xyz \
    >"$out/convert.jsonl"
[[ $? -eq 1 && $(wc -l <"$out/convert.jsonl") -eq 4 ]] || failed=1
if ((failed)); then
  echo "memcheck: FAILED" >&2
  exit 1
fi
echo "memcheck: clean"
