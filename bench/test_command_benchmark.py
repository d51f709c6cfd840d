#!/usr/bin/python3
"""`rotviz test` on the 14 presets' stills at 640x360 with -j 2 (issue 15: under 10 s on the
project's 2-core machine): `rotviz test --init` makes the suite and its goldens, then the suite
is run --repeats times; each run's wall time and CPU time (user + system, the worker processes
included) are printed, and the best.

    bench/test_command_benchmark.py [--rotviz build/rotviz] [--jobs 2] [--repeats 3]

The renderer is pinned as in the tests (LP_NUM_THREADS=2, LP_NATIVE_VECTOR_WIDTH=128). On a
shared machine the CPU time varies less than the wall time.
"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rotviz", default="build/rotviz")
    parser.add_argument("--jobs", default="2")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rotviz = os.path.abspath(args.rotviz)
    env = dict(os.environ, LP_NUM_THREADS="2", LP_NATIVE_VECTOR_WIDTH="128")
    with tempfile.TemporaryDirectory() as d:
        suite = os.path.join(d, "suite")
        subprocess.run([rotviz, "test", "--init", suite, "-j", args.jobs], env=env, check=True,
                       stdout=subprocess.DEVNULL)
        manifest = os.path.join(suite, "rotviz-test.json")
        walls, cpus = [], []
        for _ in range(args.repeats):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            p = subprocess.run([rotviz, "test", manifest, "-j", args.jobs], env=env,
                               capture_output=True, text=True)
            wall = time.perf_counter() - start
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            if p.returncode != 0:
                sys.exit(f"rotviz test failed ({p.returncode}):\n{p.stdout}{p.stderr}")
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            walls.append(wall)
            cpus.append(cpu)
            print(f"14 presets' stills at 640x360, -j {args.jobs}: {wall:.2f} s wall, "
                  f"{cpu:.2f} s CPU; {p.stdout.strip().splitlines()[-1]}")
        print(f"best: {min(walls):.2f} s wall, {min(cpus):.2f} s CPU (limit: 10 s wall)")


if __name__ == "__main__":
    main()
