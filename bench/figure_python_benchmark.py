#!/usr/bin/python3
"""Figures from the Python module `rotviz` against matplotlib and the command line, in one run
(issue 26, item 4).

    PYTHONPATH=build/python bench/figure_python_benchmark.py [--rotviz build/rotviz]
        [--repeats 7] [--warmup 2] [--sweep 30] [--keep DIR]

Every comparison is a ratio of two sides measured in this run, interleaved (each repeat runs
every side once, so a busy machine slows them alike); the first --warmup repeats are dropped and
the median of the remaining --repeats is printed: wall time (perf_counter), CPU time and minor
page faults (the process's, llvmpipe's threads included, plus waited-for children's: the `rotviz
render` process). The load average is printed before, between and after the parts.

  1. one figure in process, 1280x720, from nothing: rotviz.Figure("rotating-frame", labels=False,
     title=False) and .render() (or .save() to PNG) against matplotlib mplot3d drawing the same
     elements (muted world frame, the axis u, the small sphere at the origin, the trails of the
     body axes' tips over [0, t], the body frame, at the preset's still t = 0.3; no text) in a
     fresh 12.8x7.2 in figure at 100 dpi on Agg: fig.canvas.draw() + np.asarray(buffer_rgba())
     (or savefig to PNG). rotviz alternates between frames 36 (the still) and 37, as its renderer
     would otherwise redraw only what changed since the figure before. Target: rotviz at least
     4x faster.
  2. the same figure saved to PNG in process against a `rotviz render ... -o PNG` process for it.
     Target: at least 10x.
  3. the per-frame cost once set up: render() of made Figures (two frames in turn, and one
     figure again, which the renderer's static layer makes cheaper) against
     canvas.draw() + buffer_rgba() of a drawn matplotlib figure.
  4. a slider sweep at 640x360: euler-gimbal (labels, title and aircraft off) at --sweep values
     of `first`, one rotviz.Figure per value (and fig.changed(first=v)) rendered, against
     matplotlib updating the artists of three rings with their axles and the body triad and
     redrawing; median and largest time a render.
matplotlib draws lines and flat arrows with the painter's algorithm; rotviz shaded tubes and
cones with 4x MSAA and a depth buffer. --keep DIR writes one image of each side there.
"""
import argparse
import itertools
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

W, H = 1280, 720
SWEEP_W, SWEEP_H = 640, 360


def clocks():
    """Wall seconds; CPU seconds (user + system) and minor page faults of this process and its
    waited-for children."""
    usage = (resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN))
    return (time.perf_counter(), sum(r.ru_utime + r.ru_stime for r in usage),
            sum(r.ru_minflt for r in usage))


def timed(fn):
    before = clocks()
    fn()
    return tuple(b - a for a, b in zip(before, clocks()))


def median(samples):
    return tuple(statistics.median(s[i] for s in samples) for i in range(3))


# --- matplotlib: the rotating-frame figure ------------------------------------------------------

U = np.array([0.45, 0.3, 1.0]) / np.linalg.norm([0.45, 0.3, 1.0])
K = np.array([[0, -U[2], U[1]], [U[2], 0, -U[0]], [-U[1], U[0], 0]])


def rot_u(phi):
    """Rodrigues: exp(phi K) = I + sin(phi) K + (1 - cos(phi)) K^2."""
    return np.eye(3) + np.sin(phi) * K + (1 - np.cos(phi)) * K @ K


def mpl_rotating_frame(t=0.3):
    """A fresh mplot3d figure of rotating-frame's elements at t (as bench/frames_benchmark.py)."""
    fig = plt.figure(figsize=(W / 100, H / 100), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1], projection="3d")
    ax.set_axis_off()
    ax.set_xlim(-1.3, 1.3), ax.set_ylim(-1.3, 1.3), ax.set_zlim(-1.3, 1.3)
    ax.view_init(elev=22, azim=40)
    muted, strong = ["#e3a3a3", "#a6cfa6", "#a3b7e0"], ["#d62728", "#2ca02c", "#1f5fd6"]
    trail = ["#ef8a8a", "#8cca8c", "#8aa8ef"]
    for i in range(3):
        ax.quiver(0, 0, 0, *(np.eye(3)[i] * 1.45), color=muted[i], linewidth=1.5,
                  arrow_length_ratio=0.08)
    ax.plot(*np.outer([-1.7, 1.7], U).T, color="#3a3a3a", linewidth=1.2)
    ax.scatter([0], [0], [0], color="#3a3a3a", s=20)
    R = rot_u(2 * np.pi * t)
    tips = np.stack([rot_u(2 * np.pi * s) for s in np.linspace(0, t, 128)])  # 128 x 3 x 3
    for i in range(3):
        ax.plot(tips[:, 0, i], tips[:, 1, i], tips[:, 2, i], color=trail[i], linewidth=2)
        ax.quiver(0, 0, 0, *R[:, i], color=strong[i], linewidth=3, arrow_length_ratio=0.15)
    return fig


def mpl_pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())


# --- matplotlib: the gimbal of the sweep ---------------------------------------------------------


def axis_rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(3)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


class MplGimbal:
    """euler-gimbal's ZYZ mechanism at its still (t = 0.9: theta 6 deg, psi 88 deg, phi = first +
    45 deg) as three rings (128-point circles, each in a plane holding its axle), their axles and
    the body triad (three arrows), set up once; update() moves the artists and redraws."""

    RADII = (1.25, 1.05, 0.85)

    def __init__(self):
        self.fig = plt.figure(figsize=(SWEEP_W / 100, SWEEP_H / 100), dpi=100)
        self.ax = self.fig.add_axes([0, 0, 1, 1], projection="3d")
        self.ax.set_axis_off()
        self.ax.set_xlim(-1.1, 1.1), self.ax.set_ylim(-1.1, 1.1), self.ax.set_zlim(-1.1, 1.1)
        self.ax.view_init(elev=28, azim=60)
        colours = ["#1f5fd6", "#2ca02c", "#1f5fd6"]
        self.rings = [self.ax.plot([], [], [], color=c, linewidth=4)[0] for c in colours]
        self.axles = [self.ax.plot([], [], [], color=c, linewidth=1.5)[0] for c in colours]
        self.triad = None
        self.s = np.linspace(0, 2 * np.pi, 128)

    def update(self, first):
        frames, R = [], np.eye(3)
        for axis, angle in ((2, first + math.radians(45)), (1, math.radians(6)),
                            (2, math.radians(88))):
            R = R @ axis_rot(axis, angle)
            frames.append((axis, R))
        for (axis, R_k), r, ring, axle in zip(frames, self.RADII, self.rings, self.axles):
            a, p = R_k[:, axis], R_k[:, (axis + 1) % 3]
            pts = r * (np.outer(np.cos(self.s), p) + np.outer(np.sin(self.s), a))
            ring.set_data_3d(pts[:, 0], pts[:, 1], pts[:, 2])
            ends = np.outer([-(r + 0.2), r + 0.2], a)
            axle.set_data_3d(ends[:, 0], ends[:, 1], ends[:, 2])
        if self.triad is not None:
            self.triad.remove()
        R = frames[-1][1] * 0.6
        self.triad = self.ax.quiver([0] * 3, [0] * 3, [0] * 3, R[0], R[1], R[2],
                                    color=["#d62728", "#2ca02c", "#1f5fd6"], linewidth=2.5,
                                    arrow_length_ratio=0.2)
        return mpl_pixels(self.fig)


# --- the run -------------------------------------------------------------------------------------


def machine(rotviz):
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                if l.startswith("model name")), "?")
    debian = open("/etc/debian_version").read().strip() if os.path.exists("/etc/debian_version") else "?"
    from rotviz._rotviz import _renderer_identity  # renders nothing; opens the context
    gl = ", ".join(_renderer_identity())
    return (f"machine: {cpu}, {os.cpu_count()} cores, Debian {debian}, {gl}; python "
            f"{platform.python_version()}, numpy {np.__version__}, matplotlib "
            f"{matplotlib.__version__}; nice {os.nice(0)}, LP_NUM_THREADS "
            f"{os.environ.get('LP_NUM_THREADS', 'unset')}")


def load():
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def run_interleaved(sides, warmup, repeats):
    samples = {name: [] for name in sides}
    for r in range(warmup + repeats):
        for name, fn in sides.items():
            s = timed(fn)
            if r >= warmup:
                samples[name].append(s)
    return {name: median(s) for name, s in samples.items()}


def report(title, results, pairs):
    print(title)
    for name, (wall, cpu, faults) in results.items():
        print(f"  {name:44s} wall {wall * 1e3:6.1f} ms  CPU {cpu * 1e3:6.1f} ms  {faults:5.0f} page faults")
    for slow, fast, target in pairs:
        (sw, sc, _), (fw, fc, _) = results[slow], results[fast]
        goal = f" (target: {target}x)" if target else ""
        print(f"  {slow} / {fast}: wall {sw / fw:.1f}x, CPU {sc / fc:.1f}x{goal}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotviz", default=os.path.join(os.path.dirname(__file__), "..", "build", "rotviz"))
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--warmup", type=int, default=2)
    ap.add_argument("--sweep", type=int, default=30)
    ap.add_argument("--keep", help="write one image of each side into this folder")
    args = ap.parse_args()

    import rotviz

    print(machine(rotviz))
    print(f"before: {load()}")
    work = tempfile.mkdtemp(prefix="rotviz-figure-bench-")
    png = os.path.join(work, "inproc.png")
    cli_png = os.path.join(work, "process.png")
    mpl_png = os.path.join(work, "mpl.png")
    options = dict(size=(W, H), labels=False, title=False)

    # The renderer keeps what it drew last (the static layer, the dirty region): a figure equal to
    # the one before costs almost nothing. Each rotviz side alternates between the still (frame
    # 36) and the next frame, so that every render draws the moving parts anew.
    frames = {"render": itertools.cycle([36, 37]), "save": itertools.cycle([36, 37])}

    def rotviz_fresh():
        image = rotviz.Figure("rotating-frame", frame=next(frames["render"]), **options).render()
        assert image.shape == (H, W, 4)

    def mpl_fresh():
        fig = mpl_rotating_frame()
        assert mpl_pixels(fig).shape == (H, W, 4)
        plt.close(fig)

    def mpl_fresh_png():
        fig = mpl_rotating_frame()
        fig.savefig(mpl_png)
        plt.close(fig)

    command = [args.rotviz, "render", "rotating-frame", "--size", f"{W}x{H}", "--set",
               "labels=false", "--set", "title=false", "-q", "-o", cli_png]
    results = run_interleaved({
        "rotviz Figure(...).render()": rotviz_fresh,
        "rotviz Figure(...).save(PNG)":
            lambda: rotviz.Figure("rotating-frame", frame=next(frames["save"]), **options).save(png),
        "matplotlib new figure, draw + buffer_rgba": mpl_fresh,
        "matplotlib new figure, savefig(PNG)": mpl_fresh_png,
        "rotviz render -o PNG (a process)": lambda: subprocess.run(command, check=True),
    }, args.warmup, args.repeats)
    report(f"1, 2. one {W}x{H} figure from nothing, median of {args.repeats}:", results, [
        ("matplotlib new figure, draw + buffer_rgba", "rotviz Figure(...).render()", 4),
        ("matplotlib new figure, savefig(PNG)", "rotviz Figure(...).save(PNG)", 4),
        ("rotviz render -o PNG (a process)", "rotviz Figure(...).save(PNG)", 10)])
    rotviz.Figure("rotating-frame", **options).save(png)
    same = np.array_equal(rotviz.load_png(png), rotviz.load_png(cli_png))
    print(f"  in-process PNG pixels equal to the process's: {same}")
    print(f"  {load()}")

    made = itertools.cycle([rotviz.Figure("rotating-frame", frame=f, **options) for f in (36, 37)])
    same_again = rotviz.Figure("rotating-frame", **options)
    drawn = mpl_rotating_frame()
    mpl_pixels(drawn)
    results = run_interleaved({
        "rotviz fig.render() (two figures in turn)": lambda: next(made).render(),
        "rotviz fig.render() (the same figure again)": same_again.render,
        "matplotlib canvas.draw() + buffer_rgba()": lambda: mpl_pixels(drawn),
    }, args.warmup, args.repeats)
    report(f"3. a frame once set up, {W}x{H}, median of {args.repeats}:", results, [
        ("matplotlib canvas.draw() + buffer_rgba()", "rotviz fig.render() (two figures in turn)", None),
        ("matplotlib canvas.draw() + buffer_rgba()", "rotviz fig.render() (the same figure again)", None)])
    print(f"  {load()}")

    values = np.radians(np.linspace(-90, 90, args.sweep))
    sweep_options = dict(size=(SWEEP_W, SWEEP_H), labels=False, title=False, aircraft=False)
    base = rotviz.Figure("euler-gimbal", **sweep_options)
    gimbal = MplGimbal()
    sides = {
        "rotviz Figure(first=v).render()":
            lambda v: rotviz.Figure("euler-gimbal", first=float(v), **sweep_options).render(),
        "rotviz fig.changed(first=v).render()": lambda v: base.changed(first=float(v)).render(),
        "matplotlib set artists, draw + buffer_rgba": gimbal.update,
    }
    per_render = {name: [] for name in sides}
    for r in range(args.warmup + args.repeats):
        for name, fn in sides.items():
            times = [timed(lambda: fn(v)) for v in values]
            if r >= args.warmup:
                per_render[name].extend(times)
    print(f"4. slider sweep, {SWEEP_W}x{SWEEP_H}, {args.sweep} values of euler-gimbal's first, "
          f"{args.repeats} sweeps (a time a render):")
    med = {}
    for name, times in per_render.items():
        walls, cpus = [t[0] for t in times], [t[1] for t in times]
        med[name] = statistics.median(walls)
        print(f"  {name:44s} wall median {med[name] * 1e3:5.1f} ms, max {max(walls) * 1e3:5.1f} ms;"
              f" CPU median {statistics.median(cpus) * 1e3:5.1f} ms;"
              f" {statistics.median(t[2] for t in times):4.0f} page faults")
    for rv in list(sides)[:2]:
        print(f"  matplotlib / {rv}: wall {med['matplotlib set artists, draw + buffer_rgba'] / med[rv]:.1f}x")
    print(f"after: {load()}")

    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        rotviz.Figure("rotating-frame", **options).save(os.path.join(args.keep, "rotviz_rotating-frame.png"))
        fig = mpl_rotating_frame()
        fig.savefig(os.path.join(args.keep, "matplotlib_rotating-frame.png"))
        plt.close(fig)
        rotviz.Figure("euler-gimbal", first=float(values[0]), **sweep_options).save(
            os.path.join(args.keep, "rotviz_euler-gimbal.png"))
        gimbal.update(values[0])
        gimbal.fig.savefig(os.path.join(args.keep, "matplotlib_euler-gimbal.png"))
    for f in (png, cli_png, mpl_png):
        if os.path.exists(f):
            os.remove(f)
    os.rmdir(work)


if __name__ == "__main__":
    main()
