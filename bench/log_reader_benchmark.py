#!/usr/bin/python3
"""Reading a 1,000,000-pose TUM log: `rotviz convert --from-file` beside numpy.loadtxt and
pandas.read_csv's C parser, on the same file in the same run (issue 25, item 6).

    bench/log_reader_benchmark.py [--rotviz build/rotviz] [--poses 1000000] [--repeats 3]

The benchmark writes the file itself: a TUM trajectory (`timestamp tx ty tz qx qy qz qw`, a
`#` header line), times from 1305031098.6659 s at 100 Hz with 4 decimals, positions with 4,
random unit quaternions with 6 (about 64 bytes a line). Sides, interleaved (each repeat runs every
side once, so a busy machine slows all alike), best of --repeats, CPU time (user + system) and
wall time:
  - rotviz convert --from-file FILE --format tum --to quat > /dev/null: the whole process,
    reading and checking the log, then writing 1,000,000 JSON lines;
  - rotviz reading only: the same with --at 0:0:1 (the whole log read and checked, one line
    written);
  - numpy.loadtxt(FILE) and pandas.read_csv(FILE, sep=" ", comment="#", header=None,
    engine="c"): the call alone, timed inside the Python process (no interpreter start-up, no
    import, no output).
Then the ratios, and rotviz's peak resident memory.
"""
import argparse
import os
import platform
import random
import resource
import subprocess
import sys
import tempfile
import time

PYTHON_SIDE = r'''
import sys, time
path, side = sys.argv[1], sys.argv[2]
if side == "numpy":
    import numpy
    c0, w0 = time.process_time(), time.perf_counter()
    a = numpy.loadtxt(path)
else:
    import pandas
    c0, w0 = time.process_time(), time.perf_counter()
    a = pandas.read_csv(path, sep=" ", comment="#", header=None, engine="c")
c, w = time.process_time() - c0, time.perf_counter() - w0
assert a.shape == (int(sys.argv[3]), 8), a.shape
print(c, w)
'''


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_rotviz(rotviz, path, extra):
    c0, w0 = children_cpu(), time.perf_counter()
    p = subprocess.run([rotviz, "convert", "--from-file", path, "--format", "tum", "--to", "quat",
                        *extra], stdout=subprocess.DEVNULL)
    assert p.returncode == 0, p.returncode
    return children_cpu() - c0, time.perf_counter() - w0


def run_python(side, path, poses):
    out = subprocess.run(["/usr/bin/python3", "-c", PYTHON_SIDE, path, side, str(poses)],
                         capture_output=True, text=True, check=True).stdout.split()
    return float(out[0]), float(out[1])


def peak_rss_mb(command):
    p = subprocess.run(["/usr/bin/time", "-f", "%M", *command], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True, check=True)
    return int(p.stderr.strip().splitlines()[-1]) / 1024


def write_log(path, poses):
    rng = random.Random(25)
    with open(path, "w") as f:
        f.write("# timestamp tx ty tz qx qy qz qw\n")
        lines = []
        for i in range(poses):
            q = [rng.gauss(0, 1) for _ in range(4)]
            n = sum(c * c for c in q) ** 0.5
            lines.append("%.4f %.4f %.4f %.4f %.6f %.6f %.6f %.6f\n" % (
                1305031098.6659 + 0.01 * i, rng.uniform(-2, 2), rng.uniform(-2, 2),
                rng.uniform(0, 2), q[1] / n, q[2] / n, q[3] / n, q[0] / n))
            if len(lines) == 10000:
                f.write("".join(lines))
                lines = []
        f.write("".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotviz", default="build/rotviz")
    ap.add_argument("--poses", type=int, default=1000000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    rotviz = os.path.abspath(a.rotviz)
    cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")]
    print(f"machine: {platform.node()}, {os.cpu_count()} cores, {cpu[0] if cpu else '?'}; "
          f"load average {os.getloadavg()[0]:.1f} at the start")
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "trajectory.txt")
        write_log(path, a.poses)
        print(f"{a.poses} poses, {os.path.getsize(path) / 1e6:.1f} MB")
        sides = {
            "rotviz convert --to quat (read + write)": lambda: run_rotviz(rotviz, path, []),
            "rotviz reading only (--at 0:0:1)": lambda: run_rotviz(rotviz, path, ["--at", "0:0:1"]),
            "numpy.loadtxt": lambda: run_python("numpy", path, a.poses),
            "pandas.read_csv (C parser)": lambda: run_python("pandas", path, a.poses),
        }
        best = {name: (float("inf"), float("inf")) for name in sides}
        for _ in range(a.repeats):
            for name, side in sides.items():
                c, w = side()
                best[name] = (min(best[name][0], c), min(best[name][1], w))
        print(f"best of {a.repeats}, interleaved:")
        for name, (c, w) in best.items():
            print(f"  {name:42s} CPU {c:6.3f} s {a.poses / c:11,.0f} poses/s   wall {w:6.3f} s")
        for rv in ("rotviz convert --to quat (read + write)", "rotviz reading only (--at 0:0:1)"):
            for other in ("pandas.read_csv (C parser)", "numpy.loadtxt"):
                print(f"  {other} / {rv}: {best[other][0] / best[rv][0]:.2f}x by CPU, "
                      f"{best[other][1] / best[rv][1]:.2f}x by wall")
        print(f"rotviz peak resident memory: "
              f"{peak_rss_mb([rotviz, 'convert', '--from-file', path, '--to', 'quat']):.1f} MB "
              f"(read + write), {peak_rss_mb([rotviz, 'convert', '--to', 'quat', '--help']):.1f} "
              f"MB for --help; load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    sys.exit(main())
