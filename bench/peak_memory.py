#!/usr/bin/python3
"""Peak resident memory of a command and every process it starts (rotviz and its ffmpeg), with
the CPU time and wall time:

    bench/peak_memory.py [--interval 0.05] -- COMMAND [ARGS...]

Every --interval seconds the process tree is read from /proc (children of each task): the
largest sum of VmRSS seen at one instant is the tree's sampled peak. Each process's own VmHWM
(the kernel's high-water mark of its resident set, never missed by sampling) is read too: their
sum bounds the tree's peak from above (processes that never ran at the same time are added as
if they had). The command's own ru_maxrss, as /usr/bin/time -v reports it (the largest of the
command and its waited-for children), is printed beside them.
"""
import argparse
import os
import resource
import subprocess
import sys
import time


def status_kib(pid, field):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def tree(pid):
    """pid and its descendants, alive now."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        try:
            for task in os.listdir(f"/proc/{p}/task"):
                with open(f"/proc/{p}/task/{task}/children") as f:
                    todo.extend(int(c) for c in f.read().split())
        except OSError:
            pass
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--interval", type=float, default=0.05)
    ap.add_argument("command", nargs=argparse.REMAINDER)
    args = ap.parse_args()
    cmd = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not cmd:
        ap.error("no command")
    start = time.perf_counter()
    p = subprocess.Popen(cmd)
    hwm = {}  # pid -> (name, VmHWM KiB)
    sampled_peak = 0
    while p.poll() is None:
        total = 0
        for pid in tree(p.pid):
            rss, peak = status_kib(pid, "VmRSS"), status_kib(pid, "VmHWM")
            if rss is None:
                continue
            total += rss
            try:
                name = open(f"/proc/{pid}/comm").read().strip()
            except OSError:
                name = "?"
            hwm[pid] = (name, max(peak or 0, hwm.get(pid, ("", 0))[1]))
        sampled_peak = max(sampled_peak, total)
        time.sleep(args.interval)
    wall = time.perf_counter() - start
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"exit status {p.returncode}; wall {wall:.1f} s; CPU (user + system, children "
          f"included) {usage.ru_utime + usage.ru_stime:.1f} s", file=sys.stderr)
    for pid, (name, peak) in sorted(hwm.items()):
        print(f"  pid {pid} {name}: VmHWM {peak / 1024:.1f} MiB", file=sys.stderr)
    print(f"sum of the processes' VmHWM (upper bound): {sum(v[1] for v in hwm.values()) / 1024:.1f} MiB",
          file=sys.stderr)
    print(f"largest sampled sum of VmRSS: {sampled_peak / 1024:.1f} MiB", file=sys.stderr)
    print(f"ru_maxrss (as /usr/bin/time -v): {usage.ru_maxrss / 1024:.1f} MiB", file=sys.stderr)
    sys.exit(p.returncode)


if __name__ == "__main__":
    main()
