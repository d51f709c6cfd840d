#!/usr/bin/python3
"""Resident memory and CPU time per frame over a long PNG sequence: whether rotviz stays the same
from its first frames to its last (no leak, no cache or queue that grows, no slowdown).

    bench/long_run.py [--rotviz build/rotviz] [--frames 20000] [--size 640x360] [--turns 4]

Renders rotating-frame without trails, turning `turns` times (angle = 2π·turns) over `frames`
frames, so frame f and frame f + frames/turns show the same view and cost the same. While it
runs, every 0.2 s: the frames written (files in the output directory), rotviz's VmRSS
(/proc/PID/status) and its CPU time, all threads summed (/proc/PID/task/*/schedstat, in ns).
Reported: VmRSS at frame frames/20 (1,000 of 20,000) against the largest after it, and the CPU
time per frame of the window [frames/20, frames/10) against the window one period before the
end ([16,000, 17,000) for 20,000 frames in 4 turns), as a ratio measured in the same run.
Run it at low priority on a shared machine: nice -n 19 bench/long_run.py.
"""
import argparse
import os
import shutil
import subprocess
import tempfile
import time


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def cpu_ns(pid):
    total = 0
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            with open(f"/proc/{pid}/task/{task}/schedstat") as f:
                total += int(f.read().split()[0])
        except OSError:
            pass
    return total


def sample_run(cmd, out_dir, interval):
    """[(seconds, frames written, VmRSS KiB, CPU ns)] while `cmd` writes into out_dir."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    start, samples = time.perf_counter(), []
    try:
        while p.poll() is None:
            try:
                samples.append((time.perf_counter() - start, len(os.listdir(out_dir)),
                                rss_kib(p.pid), cpu_ns(p.pid)))
            except (OSError, StopIteration):
                pass
            time.sleep(interval)
    finally:
        if p.poll() is None:
            p.kill()
    if p.wait() != 0:
        raise SystemExit(f"rotviz failed: exit {p.returncode}")
    return samples


def at(samples, frame):
    """The first sample with at least `frame` frames written."""
    return next(s for s in samples if s[1] >= frame)


def window(samples, first, last):
    """(CPU ms per frame, frames/s) between the samples at `first` and `last` frames."""
    a, b = at(samples, first), at(samples, last)
    frames = b[1] - a[1]
    return (b[3] - a[3]) / 1e6 / frames, frames / (b[0] - a[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotviz", default=os.path.join(os.path.dirname(__file__), "..", "build", "rotviz"))
    ap.add_argument("--frames", type=int, default=20000)
    ap.add_argument("--size", default="640x360")
    ap.add_argument("--turns", type=int, default=4)
    ap.add_argument("--interval", type=float, default=0.2)
    args = ap.parse_args()
    n, period = args.frames, args.frames // args.turns
    work = tempfile.mkdtemp(prefix="rotviz-long-")
    try:
        out = os.path.join(work, "seq")
        os.mkdir(out)
        cmd = [args.rotviz, "render", "rotating-frame", "--set", f"frames={n}", "--set",
               f"angle={2 * args.turns}*pi", "--set", "trails=false", "--frames", f"0:{n}",
               "--size", args.size, "-q", "-o", out]
        samples = sample_run(cmd, out, args.interval)
        early = at(samples, n // 20)
        later = [s[2] for s in samples if s[1] >= n // 20]
        print(f"{n} frames {args.size}, {args.turns} turns (period {period} frames), "
              f"{len(samples)} samples, {samples[-1][0]:.0f} s")
        print(f"VmRSS at frame {early[1]}: {early[2] / 1024:.1f} MiB; after it: "
              f"{min(later) / 1024:.1f}..{max(later) / 1024:.1f} MiB "
              f"({100 * (max(later) / early[2] - 1):+.1f}% at most)")
        w1 = (n // 20, n // 10)
        w2 = (w1[0] + (args.turns - 1) * period, w1[1] + (args.turns - 1) * period)
        (c1, r1), (c2, r2) = window(samples, *w1), window(samples, *w2)
        print(f"frames {w1[0]}-{w1[1]}: {c1:.2f} CPU-ms a frame, {r1:.0f} frames/s")
        print(f"frames {w2[0]}-{w2[1]}: {c2:.2f} CPU-ms a frame, {r2:.0f} frames/s")
        print(f"later / earlier: CPU per frame {c2 / c1:.3f}, frames/s {r2 / r1:.3f}")
        for k in range(args.turns):
            a = k * period + n // 20
            c, r = window(samples, a, a + n // 20)
            print(f"  turn {k + 1}, frames {a}-{a + n // 20}: {c:.2f} CPU-ms a frame, "
                  f"{r:.0f} frames/s, VmRSS {at(samples, a)[2] / 1024:.1f} MiB")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
