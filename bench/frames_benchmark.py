#!/usr/bin/python3
"""Frames/s of the 120-frame 1280x720 rotating-frame animation: rotviz writing PNGs, rotviz
writing an MP4 (ffmpeg fed on a pipe), and an equivalent matplotlib mplot3d script writing PNGs,
measured in the same run; plus one 1920x1080 figure's whole-process time.

    bench/frames_benchmark.py [--rotviz build/rotviz] [--frames 120] [--repeats 3]

The sides draw the same elements (muted world frame, body frame exp(ω̂ t), the axis u, trails
of the body axes' tips) at the same size; each time is the whole process (start-up included,
and for the MP4 ffmpeg's finishing of the file), best of --repeats, the sides interleaved so
that a busy machine slows all of them alike. The CPU time (user + system, children included:
ffmpeg for the MP4) is printed too: on a shared machine it varies less than the wall time.
matplotlib draws with the painter's algorithm (depth order wrong where arrows cross); rotviz
with 4x MSAA and a depth buffer.
"""
import argparse
import os
import platform
import resource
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
    """(wall seconds, CPU seconds of the process and its waited-for children)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def frames_of(video):
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                        "stream=nb_read_frames", "-of", "csv=p=0", video],
                       check=True, capture_output=True, text=True)
    return int(p.stdout.strip())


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
        video = os.path.join(work, "rotviz.mp4")
        os.makedirs(mp)
        script = os.path.join(work, "mpl_frames.py")
        open(script, "w").write(MATPLOTLIB_SIDE)
        n = args.frames
        # The same elements as the matplotlib side, which draws no text; the figure's labels,
        # title and caption are timed on their own line.
        with_text = [args.rotviz, "render", "rotating-frame",
                     "--frames", f"0:{n}", "--size", "1280x720", "-q"]
        render = with_text + ["--set", "labels=false", "--set", "title=false", "-o"]
        png_times, text_times, mp4_times, mpl_times = [], [], [], []
        for _ in range(args.repeats):
            shutil.rmtree(rv, ignore_errors=True)
            png_times.append(timed(render + [rv]))
            shutil.rmtree(rv, ignore_errors=True)
            text_times.append(timed(with_text + ["-o", rv]))
            mp4_times.append(timed(render + [video]))
            mpl_times.append(timed([sys.executable, script, mp, str(n)]))
        assert len(os.listdir(rv)) == n and len(os.listdir(mp)) == n, "every side must write every frame"
        assert frames_of(video) == n, "the MP4 must hold every frame"
        (r, r_cpu), (v, v_cpu), (m, m_cpu) = min(png_times), min(mp4_times), min(mpl_times)
        t, t_cpu = min(text_times)
        print(f"{n} frames 1280x720, best of {args.repeats} (whole process; CPU = user + system):")
        print(f"  rotviz PNG  {r:7.2f} s  {n / r:7.1f} frames/s  CPU {1000 * r_cpu / n:5.1f} ms a frame")
        print(f"  with text   {t:7.2f} s  {n / t:7.1f} frames/s  CPU {1000 * t_cpu / n:5.1f} ms a frame"
              "  (labels, title, caption: not in the comparison)")
        print(f"  rotviz MP4  {v:7.2f} s  {n / v:7.1f} frames/s  CPU {1000 * v_cpu / n:5.1f} ms a frame"
              f"  ({os.path.getsize(video) / 1e6:.2f} MB)")
        print(f"  matplotlib  {m:7.2f} s  {n / m:7.1f} frames/s  CPU {1000 * m_cpu / n:5.1f} ms a frame")
        print(f"  MP4 / PNG   {r / v:7.2f}x the PNG path's frames/s (target: 1.5x)")
        print(f"  PNG / mpl   {m / r:7.1f}x matplotlib's frames/s (target: 5x)")

        fig = os.path.join(work, "fig1080.png")
        single = [timed([args.rotviz, "render", "rotating-frame", "--size", "1920x1080", "-q", "-o", fig])[0]
                  for _ in range(5)]
        print(f"one 1920x1080 figure, whole process: median {statistics.median(single):.3f} s "
              f"(target: under 0.5 s)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
