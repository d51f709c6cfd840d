#!/bin/bash
# Vector figures (issue 14): every preset's PDF and SVG at 1920x1080, whole process each, with
# wall and CPU time (user + sys; the machine is shared, so CPU time is the steadier figure) and
# the file size. Usage: bench/vector_benchmark.sh build/rotviz [OUT_DIR]
set -euo pipefail
rotviz=$(realpath "$1")
out=${2:-$(mktemp -d)}
mkdir -p "$out"
printf '%-24s %5s %9s %9s %9s\n' preset fmt wall_s cpu_s bytes
for preset in $("$rotviz" list | awk '{print $1}'); do
  for fmt in pdf svg; do
    file="$out/$preset.$fmt"
    t=$( { /usr/bin/time -f '%e %U %S' "$rotviz" render "$preset" -o "$file" --size 1920x1080 -q; } 2>&1 )
    read -r wall user sys <<<"$t"
    printf '%-24s %5s %9s %9.2f %9d\n' "$preset" "$fmt" "$wall" "$(echo "$user + $sys" | bc)" \
      "$(stat -c %s "$file")"
  done
done
