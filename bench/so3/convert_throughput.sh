#!/usr/bin/env bash
# Throughput of `rotviz convert` through JSON Lines: rotations per second on N generated lines
# (default 1e6), for a mix of all five input kinds, for a small and for a full --to list.
# Usage: bench/so3/convert_throughput.sh [path/to/rotviz] [N]
set -euo pipefail
ROTVIZ=${1:-build/rotviz}
N=${2:-1000000}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

/usr/bin/python3 - "$N" > "$TMP/in.jsonl" <<'PY'
import json, math, random, sys
n = int(sys.argv[1])
rng = random.Random(1)
out = []
seqs = ["ZYZ", "XYZ", "zyx", "zxz"]
for i in range(n):
    q = [rng.gauss(0, 1) for _ in range(4)]
    k = i % 5
    if k == 0:
        out.append('{"quat":[%r,%r,%r,%r],"id":%d}' % (*q, i))
    elif k == 1:
        out.append('{"rotvec":[%r,%r,%r]}' % tuple(rng.uniform(-1.8, 1.8) for _ in range(3)))
    elif k == 2:
        out.append('{"axis_angle":{"axis":[%r,%r,%r],"angle":%r}}'
                   % (*q[:3], rng.uniform(0, math.pi)))
    elif k == 3:
        out.append('{"euler":{"seq":"%s","angles":[%r,%r,%r]}}'
                   % (seqs[i % 4], *[rng.uniform(-3, 3) for _ in range(3)]))
    else:
        n2 = math.sqrt(sum(c * c for c in q)); w, x, y, z = (c / n2 for c in q)
        m = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
             [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
             [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
        out.append('{"matrix":%s}' % json.dumps(m, separators=(",", ":")))
sys.stdout.write("\n".join(out) + "\n")
PY

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "input: $N lines, $(du -h "$TMP/in.jsonl" | cut -f1), kinds quat/rotvec/axis_angle/euler/matrix in turn"
for TO in quat "matrix,quat,rotvec,axis-angle,euler:ZYZ,euler:xyz"; do
  best=""
  for run in 1 2 3; do
    start=$(date +%s.%N)
    "$ROTVIZ" convert --to "$TO" < "$TMP/in.jsonl" > "$TMP/out.jsonl"
    end=$(date +%s.%N)
    t=$(echo "$end - $start" | bc -l)
    if [ -z "$best" ] || (( $(echo "$t < $best" | bc -l) )); then best=$t; fi
  done
  lines=$(wc -l < "$TMP/out.jsonl")
  errors=$(grep -c '"error"' "$TMP/out.jsonl" || true)
  rate=$(echo "$N / $best" | bc -l)
  printf -- "--to %-48s %8.3f s  %10.0f rotations/s  (%d lines out, %d errors; best of 3)\n" \
    "$TO" "$best" "$rate" "$lines" "$errors"
done
