#!/usr/bin/python3
"""Frames/s of the 120-frame 1280x720 rotating-frame animation written as PNGs, rotviz beside
an equivalent matplotlib mplot3d script in the same run, plus one 1920x1080 figure's
whole-process time.

    bench/frames_benchmark.py [--rotviz build/rotviz] [--frames 120] [--repeats 3]

Both sides draw the same elements (muted world frame, body frame exp(ω̂ t), the axis u,
trails of the body axes' tips) at the same size and write one PNG per frame; each side's time
is the whole process (start-up included), best of --repeats. matplotlib draws with the
painter's algorithm (depth order wrong where arrows cross); rotviz with 4x MSAA and a depth
buffer.
"""
import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

MATPLOTLIB_SIDE = r'''
import sys, numpy as np, matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, frames = sys.argv[1], int(sys.argv[2])
u = np.array([0.45, 0.3, 1.0]); u /= np.linalg.norm(u)
K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
def rot(phi):  # Rodrigues: I + sin(phi) K + (1 - cos(phi)) K^2
    return np.eye(3) + np.sin(phi) * K + (1 - np.cos(phi)) * K @ K

fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
ax = fig.add_axes([0, 0, 1, 1], projection="3d")
for f in range(frames):
    t = f / frames
    ax.cla(); ax.set_axis_off()
    ax.set_xlim(-1.3, 1.3); ax.set_ylim(-1.3, 1.3); ax.set_zlim(-1.3, 1.3)
    ax.view_init(elev=22, azim=40)
    muted = ["#e3a3a3", "#a6cfa6", "#a3b7e0"]; strong = ["#d62728", "#2ca02c", "#1f5fd6"]
    trail = ["#ef8a8a", "#8cca8c", "#8aa8ef"]
    for i in range(3):
        e = np.eye(3)[i] * 1.45
        ax.quiver(0, 0, 0, *e, color=muted[i], linewidth=1.5, arrow_length_ratio=0.08)
    ax.plot(*np.outer([-1.7, 1.7], u).T, color="#3a3a3a", linewidth=1.2)
    R = rot(2 * np.pi * t)
    taus = np.linspace(0, t, 128)
    for i in range(3):
        if t > 0:
            pts = np.array([rot(2 * np.pi * s)[:, i] for s in taus])
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=trail[i], linewidth=2)
        ax.quiver(0, 0, 0, *R[:, i], color=strong[i], linewidth=3, arrow_length_ratio=0.15)
    fig.savefig(f"{out}/frame_{f:05d}.png")
'''


def timed(cmd, env=None):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotviz", default=os.path.join(os.path.dirname(__file__), "..", "build", "rotviz"))
    ap.add_argument("--frames", type=int, default=120)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    print(f"machine: {platform.platform()}, {os.cpu_count()} cores, {cpu}")
    work = tempfile.mkdtemp(prefix="rotviz-bench-")
    try:
        rv = os.path.join(work, "rotviz"); mp = os.path.join(work, "mpl")
        os.makedirs(mp)
        script = os.path.join(work, "mpl_frames.py")
        open(script, "w").write(MATPLOTLIB_SIDE)
        n = args.frames
        rotviz_times, mpl_times = [], []
        for _ in range(args.repeats):
            shutil.rmtree(rv, ignore_errors=True)
            rotviz_times.append(timed([args.rotviz, "render", "rotating-frame", "--frames", f"0:{n}",
                                       "--size", "1280x720", "-q", "-o", rv]))
            mpl_times.append(timed([sys.executable, script, mp, str(n)]))
        assert len(os.listdir(rv)) == n and len(os.listdir(mp)) == n, "both sides must write every frame"
        r, m = min(rotviz_times), min(mpl_times)
        print(f"{n} frames 1280x720 to PNG, best of {args.repeats} (whole process):")
        print(f"  rotviz      {r:7.2f} s  {n / r:7.1f} frames/s")
        print(f"  matplotlib  {m:7.2f} s  {n / m:7.1f} frames/s")
        print(f"  ratio       {m / r:7.1f}x matplotlib's frames/s (target: 10x)")

        fig = os.path.join(work, "fig1080.png")
        single = [timed([args.rotviz, "render", "rotating-frame", "--size", "1920x1080", "-q", "-o", fig])
                  for _ in range(5)]
        print(f"one 1920x1080 figure, whole process: median {statistics.median(single):.3f} s "
              f"(target: under 0.5 s)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
