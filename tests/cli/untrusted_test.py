#!/usr/bin/python3
"""CLI tests of issue 31's crash and hang findings: files from other people that crashed rotviz
or made it run for ever, and stop signals that it ignored (docs/hardening.md, "Work budget" and
"Stop signals").

Usage: untrusted_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
Only the standard library: PNGs are written and read by hand (cli_test's helpers).
"""
import json
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test  # noqa: E402  (the shared helpers: run, check, one-line errors, PNG headers)
from cli_test import Failure, check, expect_ok, expect_one_line_error  # noqa: E402

CASES = {}
# A hang detector, never a timing comparison: a stop takes a few milliseconds of evaluation and
# the process's exit (docs/hardening.md states the measured latency); before the fix these
# runs took from tens of seconds to for ever.
HANG_SECONDS = 5


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def write(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png_with_text(keyword, text):
    """A valid 1x1 RGBA PNG holding one tEXt chunk."""
    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
            chunk(b"tEXt", keyword.encode("latin-1") + b"\0" + text.encode("latin-1")) +
            chunk(b"IDAT", zlib.compress(b"\0\0\0\0\0")) + chunk(b"IEND", b""))


# --- 1. A PNG whose record is nested 100000 deep ------------------------------------------

@case
def deep_png_record_is_refused():
    with tempfile.TemporaryDirectory() as d:
        for depth in (100000, 66):
            png = os.path.join(d, f"deep{depth}.png")
            with open(png, "wb") as f:
                # A record with its other keys absent: the scene is read (and copied) first.
                f.write(png_with_text("rotviz:scene",
                                      '{"scene": ' + "[" * depth + "]" * depth + "}"))
            out = os.path.join(d, "out.png")
            err = expect_one_line_error("render", "--from-png", png, "-o", out,
                                        contains=("JSON nested more than 65 deep", png))
            check(not os.path.exists(out), f"{out} was written:\n{err}")
        # The record of a real figure still renders again (a scene 64 deep is the record's 65).
        fig = os.path.join(d, "fig.png")
        expect_ok("render", "rotating-frame", "--size", "64x36", "-q", "-o", fig)
        expect_ok("render", "--from-png", fig, "-q", "-o", os.path.join(d, "again.png"))


# --- 2. Labels at the documented limits ---------------------------------------------------

def labels_scene(count, text):
    elements = [{"type": "label", "at": [0.001 * i, 0, 0], "text": text} for i in range(count)]
    return json.dumps({"name": "labels", "elements": elements})


@case
def labels_at_the_limits_render():
    with tempfile.TemporaryDirectory() as d:
        cases = [(200, "ten chars."), (1000, "abc"), (1000, "L" * 256)]  # the limits: 1000, 256
        for count, text in cases:
            scene = write(os.path.join(d, f"labels{count}_{len(text)}.json"),
                          labels_scene(count, text))
            out = os.path.join(d, "labels.png")
            code, _, err = cli_test.run("render", scene, "--size", "320x180", "-q", "-o", out)
            check(code == 0, f"{count} labels of {len(text)} bytes: exit {code}:\n{err}")
            bare = os.path.join(d, "bare.png")
            expect_ok("render", scene, "--set", "labels=false", "--size", "320x180", "-q",
                      "-o", bare)
            w, h, rows = cli_test.png_pixels(out)
            check((w, h) == (320, 180), f"{out}: {w}x{h}")
            check(rows != cli_test.png_pixels(bare)[2],
                  f"{count} labels of {len(text)} bytes: no label was drawn")
        # Beyond them: one line each.
        over = write(os.path.join(d, "over.json"), labels_scene(1001, "abc"))
        expect_one_line_error("render", over, "-o", os.path.join(d, "x.png"),
                              contains=("over.json.elements[1000]", "more than 1000 labels"))
        long = write(os.path.join(d, "long.json"), labels_scene(1, "L" * 257))
        expect_one_line_error("render", long, "-o", os.path.join(d, "x.png"),
                              contains=("long.json.elements[0]",
                                        "a label of 257 bytes; the limit is 256"))


# --- 3. Small scenes of endless work ------------------------------------------------------

def expression_fan_out(levels):
    """d0 = "t + 1", each dN the sum of ten copies of dN-1."""
    define = {"d0": "t + 1"}
    for n in range(1, levels + 1):
        define[f"d{n}"] = " + ".join([f"d{n - 1}"] * 10)
    return define


def rotation_fan_out(levels):
    """R0 a turn about z, each RN a compose of eight copies of RN-1."""
    define = {"R0": {"axis_angle": {"axis": [0, 0, 1], "angle": "0.1 * t"}}}
    for n in range(1, levels + 1):
        define[f"R{n}"] = {"compose": [f"R{n - 1}"] * 8}
    return define


@case
def endless_scenes_are_refused():
    with tempfile.TemporaryDirectory() as d:
        scenes = {
            "expressions": {"name": "e", "define": expression_fan_out(16),
                            "elements": [{"type": "sphere", "radius": "d16"}]},
            "rotations": {"name": "r", "define": rotation_fan_out(16),
                          "elements": [{"type": "frame"}, {"type": "frame", "rotation": "R16"}]},
        }
        for kind, scene in scenes.items():
            path = write(os.path.join(d, kind + ".json"), json.dumps(scene))
            check(os.path.getsize(path) < 1400, f"{path}: {os.path.getsize(path)} bytes")
            element = "elements[1]" if kind == "rotations" else "elements[0]"
            args = ["render", path, "--size", "64x36", "-o", os.path.join(d, kind + ".png")]
            try:
                code, _, err = cli_test.run(*args, timeout=60)
            except subprocess.TimeoutExpired:
                raise Failure(f"{kind}: still running after 60 s")
            check(code == 2 and err.count("\n") == 1, f"{kind}: exit {code}:\n{err}")
            check(f"{path}.{element}" in err and "work budget of 5000000 units" in err,
                  f"{kind}: the message names neither the element nor the limit:\n{err}")


# --- 4. Stop signals in a long evaluation -------------------------------------------------

def slow_scene(d):
    """Frames each near the work budget: d6, 10^6 uses of d0 (4.2 million units)."""
    scene = {"name": "slow", "define": expression_fan_out(6), "timeline": {"frames": 300},
             "elements": [{"type": "sphere", "radius": "0.1 + 0 * d6"}]}
    return write(os.path.join(d, "slow.json"), json.dumps(scene))


def stop_after(sig, args, delay, cwd):
    """Starts rotviz, sends `sig` after `delay` seconds; returns (exit code, stderr, seconds
    from the signal to the exit)."""
    p = subprocess.Popen([cli_test.ROTVIZ, *args], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, cwd=cwd)
    try:
        time.sleep(delay)
        if p.poll() is not None:
            raise Failure(f"rotviz ended before the signal (exit {p.returncode}): "
                          + p.stderr.read())
        sent = time.monotonic()
        p.send_signal(sig)
        try:
            _, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            raise Failure(f"rotviz {' '.join(args)} still running 60 s after {sig.name}")
        return p.returncode, err, time.monotonic() - sent
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()


def everything_under(d):
    return sorted(os.path.relpath(os.path.join(r, n), d)
                  for r, dirs, files in os.walk(d) for n in dirs + files)


def processes_naming(path):
    """Pids of processes whose command line names `path` (rotviz test's workers name the
    manifest)."""
    pids = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if path.encode() in f.read().split(b"\0"):
                    pids.append(pid)
        except OSError:
            continue
    return pids


@case
def signals_stop_a_long_evaluation():
    # --sheet evaluates its 256 tiles before the first is drawn: 256 frames near the budget.
    for sig, status in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
        with tempfile.TemporaryDirectory() as d:
            scene = slow_scene(d)
            before = everything_under(d)
            code, err, seconds = stop_after(
                sig, ["render", scene, "--sheet", "0:256", "--size", "64x36", "-o", "sheet.png"],
                1.0, d)
            check(code == status, f"{sig.name}: exit {code}, expected {status}:\n{err}")
            check(err.count("\n") == 1 and sig.name in err, f"{sig.name}: stderr:\n{err}")
            check(seconds < HANG_SECONDS, f"{sig.name}: ended {seconds:.1f} s after the signal")
            check(everything_under(d) == before,
                  f"{sig.name}: files left: {set(everything_under(d)) - set(before)}")


@case
def signals_stop_rotviz_test_and_its_workers():
    for sig, status in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
        with tempfile.TemporaryDirectory() as d:
            slow_scene(d)
            figures = [{"name": f"slow{i}", "scene": "slow.json", "frames": "0:32",
                        "size": "64x36", "golden": f"slow{i}.png"} for i in range(2)]
            manifest = write(os.path.join(d, "m.json"), json.dumps({"figures": figures}))
            before = everything_under(d)
            code, err, seconds = stop_after(sig, ["test", manifest, "--jobs", "2"], 1.5, d)
            check(code == status, f"{sig.name}: exit {code}, expected {status}:\n{err}")
            check(seconds < HANG_SECONDS, f"{sig.name}: ended {seconds:.1f} s after the signal")
            # The report directory was made before the workers started; nothing is in it.
            left = set(everything_under(d)) - set(before)
            check(left <= {"rotviz-report", os.path.join("rotviz-report", "figures")},
                  f"{sig.name}: files left: {left}")
            time.sleep(0.2)
            check(not processes_naming(manifest),
                  f"{sig.name}: workers left: {processes_naming(manifest)}")


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
