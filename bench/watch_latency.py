#!/usr/bin/python3
"""Save-to-screen latency of `rotviz view --watch` (issue 16, item 1: under 300 ms for the presets
at 1280x720). For every preset: the headless viewer watches a copy of it; this script saves the
file as an editor does (a temporary file renamed over it) and times the save until the script's
next screenshot of the window is on disk (the reload, the figure, the panel, and the window's PNG
encoding, which a real window does not pay). The viewer's own "reloaded in N ms" (from the save
seen to the new figure drawn) is reported beside it, with its CPU time (all threads), which the
other users of a shared machine distort less, and the CPU time of the whole viewer process.

Usage: bench/watch_latency.py [ROTVIZ] [RELOADS]   (default build/rotviz, 5 reloads a preset)
"""
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROTVIZ = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "rotviz")
RELOADS = int(sys.argv[2]) if len(sys.argv) > 2 else 5
ENV = dict(os.environ, LP_NUM_THREADS="2", LP_NATIVE_VECTOR_WIDTH="128")


def main():
    presets = sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, "assets", "scenes")))
    print(f"{RELOADS} saves a preset, 1280x720, save to screenshot on disk / the viewer's reload:")
    worst = []
    for preset in presets:
        with open(os.path.join(ROOT, "assets", "scenes", preset + ".json")) as f:
            source = f.read()
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, preset + ".json")
            with open(path, "w") as f:
                f.write(source)
            shots = [os.path.join(d, f"s{i}.png") for i in range(RELOADS + 1)]
            steps = [{"screenshot": shots[0]}]
            for s in shots[1:]:
                steps += [{"wait_reload": 60000}, {"screenshot": s}]
            with open(os.path.join(d, "steps.json"), "w") as f:
                json.dump(steps, f)
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            p = subprocess.Popen([ROTVIZ, "view", path, "--watch", "--headless", "--script",
                                  os.path.join(d, "steps.json")], stderr=subprocess.PIPE,
                                 text=True, env=ENV)
            latencies = []
            for i, shot in enumerate(shots):
                if i > 0:
                    tmp = os.path.join(d, ".save.tmp")
                    with open(tmp, "w") as f:
                        f.write(source + " " * i)  # a new save of the same scene
                    start = time.monotonic()
                    os.rename(tmp, path)
                while not os.path.exists(shot):
                    time.sleep(0.001)
                if i > 0:
                    latencies.append(1000 * (time.monotonic() - start))
            _, err = p.communicate()
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            reloads = [float(m) for m in re.findall(r"reloaded .* in (\d+) ms", err)]
            cpus = [float(m) for m in re.findall(r"reloaded .* \(CPU (\d+) ms\)", err)]
            if p.returncode != 0 or len(reloads) != RELOADS:
                print(f"  {preset}: failed (exit {p.returncode}):\n{err}")
                continue
            worst.append(max(latencies))
            print(f"  {preset:28s} median {statistics.median(latencies):5.0f} ms, "
                  f"max {max(latencies):5.0f} ms / reload median {statistics.median(reloads):4.0f}"
                  f" ms, CPU {statistics.median(cpus):4.0f} ms;  whole viewer CPU {cpu:.2f} s")
    print(f"slowest save to screen: {max(worst):.0f} ms (target: under 300 ms)")


if __name__ == "__main__":
    main()
