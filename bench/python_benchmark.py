#!/usr/bin/python3
"""The Python module `rotviz` against its peers, in one run (issue 26, item 4).

    PYTHONPATH=build/python bench/python_benchmark.py [--rotviz build/rotviz] [--repeats 3]
        [--quaternions 1000000]

Sides, interleaved (each repeat runs every side once, so a busy machine slows all alike), best of
--repeats, CPU time (process_time) and wall time:
  - conversion: rotviz.convert(q, "quat", "euler:ZYZ") of --quaternions random unit quaternions
    against scipy's Rotation.from_quat(q_xyzw).as_euler("ZYZ") on the same array;
  - import: `import rotviz` in a fresh interpreter (python3 -X importtime's total for rotviz),
    cold (the first of the run) and warm (the best of the rest).
Then the ratios. Prints the machine first.
"""
import argparse
import os
import platform
import subprocess
import sys
import time

import numpy as np


def best(samples):
    return min(s[0] for s in samples), min(s[1] for s in samples)


def timed(fn):
    c0, w0 = time.process_time(), time.perf_counter()
    fn()
    return time.process_time() - c0, time.perf_counter() - w0


def import_time():
    """Microseconds `import rotviz` took in a fresh interpreter (its own line of -X importtime)."""
    p = subprocess.run([sys.executable, "-X", "importtime", "-c", "import rotviz"],
                       capture_output=True, text=True, check=True)
    for line in p.stderr.splitlines():
        fields = [f.strip() for f in line.split("|")]
        if len(fields) == 3 and fields[2] == "rotviz":
            return int(fields[1]) / 1e6
    raise RuntimeError(p.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quaternions", type=int, default=1_000_000)
    args = parser.parse_args()

    import rotviz
    from scipy.spatial.transform import Rotation

    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}; python {platform.python_version()}, numpy "
          f"{np.__version__}")
    rng = np.random.default_rng(1)
    q = rng.normal(size=(args.quaternions, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q_xyzw = np.ascontiguousarray(q[:, [1, 2, 3, 0]])

    sides = {"rotviz.convert": lambda: rotviz.convert(q, "quat", "euler:ZYZ"),
             "scipy from_quat.as_euler": lambda: Rotation.from_quat(q_xyzw).as_euler("ZYZ")}
    samples = {name: [] for name in sides}
    imports = []
    for _ in range(args.repeats):
        for name, fn in sides.items():
            samples[name].append(timed(fn))
        imports.append(import_time())
    # Both give the same angles (canonical ranges agree away from gimbal lock).
    diff = np.abs(rotviz.convert(q, "quat", "euler:ZYZ") - Rotation.from_quat(q_xyzw).as_euler("ZYZ"))
    print(f"{args.quaternions} quaternions to ZYZ Euler angles (largest difference "
          f"{np.max(diff[np.abs(diff) < np.pi]):.1e} rad):")
    results = {name: best(s) for name, s in samples.items()}
    for name, (cpu, wall) in results.items():
        print(f"  {name:28s} CPU {cpu:7.3f} s  wall {wall:7.3f} s")
    (rc, rw), (sc, sw) = results["rotviz.convert"], results["scipy from_quat.as_euler"]
    print(f"  ratio scipy / rotviz: CPU {sc / rc:.1f}x, wall {sw / rw:.1f}x")
    print(f"import rotviz: cold {imports[0] * 1e3:.1f} ms, warm {min(imports[1:] or imports) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
