#!/usr/bin/python3
"""CLI tests of live reload (issue 16, item 1): `rotviz render FILE.json --watch` and the headless
`rotviz view FILE.json --watch` with a script that waits for reloads, driven as an editor would
drive them (a rewrite in place, a temporary file renamed over the scene, a broken save, deletion
and re-creation, Ctrl-C); the bad input of the new flags; and the tutorial's scene files
(docs/tutorial.md, examples/tutorial/).

Usage: watch_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases)
Waits poll for a condition (a line on stderr, a file on disk) up to WAIT seconds, never sleep a
fixed time, so that a loaded machine is slow but not wrong.
"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time

import cli_test
from cli_test import case, check, expect_ok, expect_one_line_error, png_pixels, read

WAIT = 90  # seconds: the longest any one step may take on a loaded machine (or under ASan)
SIZE = "160x90"
VIEW_SIZE = "240x400"  # tall enough for the panel to show the reload error under its controls


def scene(angle_deg, tilt=0.0, broken=False):
    """A small scene: a body frame turned by `angle` about an axis tilted by `tilt` from z."""
    text = json.dumps({
        "name": "watched",
        "title": "Watched",
        "parameters": [
            {"name": "angle", "type": "angle", "default": f"{angle_deg} * deg",
             "min": "-2 * pi", "max": "2 * pi", "description": "the turn"},
            {"name": "tilt", "type": "number", "default": tilt, "min": -1, "max": 1,
             "description": "the axis's x component"},
        ],
        "camera": {"azimuth": "40 * deg", "elevation": "22 * deg", "distance": 5},
        "elements": [
            {"type": "frame", "style": "world"},
            {"type": "frame", "rotation": {"axis_angle": {"axis": "[tilt, 0, 1]",
                                                          "angle": "angle"}}},
        ],
    }, indent=1)
    # A broken save: a doubled comma on line 3, as a slip of the hand would make.
    return text.replace('"title": "Watched",', '"title": "Watched",,') if broken else text


def write_in_place(path, text):
    with open(path, "w") as f:
        f.write(text)


def write_by_rename(path, text):
    """As most editors save: a temporary file beside it, then renamed over it."""
    tmp = os.path.join(os.path.dirname(path), ".watched.json.swp")
    with open(tmp, "w") as f:
        f.write(text)
    os.rename(tmp, path)


def wait_for(condition, what):
    deadline = time.monotonic() + WAIT
    while not condition():
        check(time.monotonic() < deadline, f"timed out after {WAIT} s waiting for {what}")
        time.sleep(0.02)


class Watcher:
    """A running `rotviz ...` whose stderr lines are collected as they come."""

    def __init__(self, *args):
        self.args = args
        self.proc = subprocess.Popen([cli_test.ROTVIZ, *args], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        self.lines = []
        self.lock = threading.Lock()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stderr:
            with self.lock:
                self.lines.append(line.rstrip("\n"))

    def log(self):
        with self.lock:
            return "\n".join(self.lines)

    def count(self, pattern):
        with self.lock:
            return sum(1 for line in self.lines if re.search(pattern, line))

    def wait_line(self, pattern, n=1):
        """Waits until `n` lines match `pattern`; fails early if the process ended."""
        def seen():
            if self.count(pattern) >= n:
                return True
            check(self.proc.poll() is None or self.count(pattern) >= n,
                  f"rotviz ended (exit {self.proc.poll()}) before {n} line(s) /{pattern}/:\n"
                  + self.log())
            return False
        try:
            wait_for(seen, f"{n} line(s) matching /{pattern}/ in:\n" + self.log())
        except cli_test.Failure:
            self.stop()
            raise

    def stop(self, sig=signal.SIGINT):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        code = self.proc.wait(timeout=WAIT)
        self.reader.join(timeout=WAIT)
        return code


WROTE = r"^rotviz: wrote 1 frame to "


def start_render(d):
    path, out = os.path.join(d, "watched.json"), os.path.join(d, "out.png")
    write_in_place(path, scene(30))
    w = Watcher("render", path, "--watch", "--size", SIZE, "-o", out)
    w.wait_line(WROTE)
    return w, path, out


def same_pixels(a, b):
    code, out, _ = cli_test.run("diff", a, b)
    return code == 0 and "identical pixels: yes" in out


# --- render --watch --------------------------------------------------------------------------

@case
def render_follows_saves_in_place_and_by_rename():
    """Each save renders again: in place, then by rename; the last figure is exactly what a plain
    `rotviz render` of the file draws."""
    with tempfile.TemporaryDirectory() as d:
        w, path, out = start_render(d)
        first = read(out)
        write_in_place(path, scene(75))
        w.wait_line(WROTE, 2)
        second = read(out)
        check(second != first, "the rewrite in place did not change the output")
        write_by_rename(path, scene(120))
        w.wait_line(WROTE, 3)
        third = read(out)
        check(third not in (first, second), "the save by rename did not change the output")
        check(w.stop() == 0, "SIGINT did not end render --watch with exit 0:\n" + w.log())
        ref = os.path.join(d, "ref.png")
        expect_ok("render", path, "--size", SIZE, "-q", "-o", ref)
        check(same_pixels(out, ref), "the watched render differs from a plain render")


@case
def render_error_keeps_the_output():
    """A broken save is one line naming the file, line and column; the output is untouched; the
    watch goes on; a wrong value and a value that fails when evaluated are named too; the next
    good save renders again."""
    with tempfile.TemporaryDirectory() as d:
        w, path, out = start_render(d)
        good, stamp = read(out), os.stat(out).st_mtime_ns
        write_in_place(path, scene(30, broken=True))
        w.wait_line(r"malformed JSON")
        line = [l for l in w.lines if "malformed JSON" in l][0]
        check(path in line and "line 3" in line and "column" in line,
              "the error does not name file, line 3 and a column: " + line)
        write_by_rename(path, scene(30).replace('"style": "world"', '"style": "wrold"'))
        # A wrong value: its path, and the line and column where the value is (line 30: the
        # first element's "style" in scene()'s layout).
        w.wait_line(r"^rotviz: " + re.escape(path) +
                    r"\.elements\[0\]\.style \(line 30, column 13\): .*'wrold'")
        # One reporter: the watch prints the very line `rotviz render` prints for that file.
        watched = [l for l in w.lines if "'wrold'" in l][0].strip()
        rc, _, err = cli_test.run("render", path, "-o", os.path.join(d, "other.png"))
        check(rc == 2 and err.strip() == watched,
              f"render and render --watch differ:\n  {err.strip()}\n  {watched}")
        # A scene that loads but cannot be evaluated (a zero axis at tilt = 0): the element's
        # path, line and column too.
        write_by_rename(path, scene(30).replace('"[tilt, 0, 1]"', '"[tilt, 0, tilt]"'))
        w.wait_line(r"^rotviz: " + re.escape(path) +
                    r"\.elements\[1\] \(line \d+, column \d+\): .*zero axis")
        check(read(out) == good and os.stat(out).st_mtime_ns == stamp,
              "a failed render touched the output")
        check(w.proc.poll() is None, "render --watch ended on a bad save:\n" + w.log())
        write_in_place(path, scene(100))
        w.wait_line(WROTE, 2)
        check(read(out) != good, "the good save after the errors did not render")
        check(w.stop() == 0, "SIGINT did not end render --watch with exit 0:\n" + w.log())
        check("terminate called" not in w.log() and "what():" not in w.log(), w.log())


@case
def render_delete_and_recreate():
    """Deleting the scene is said once and keeps watching; creating it again renders it."""
    with tempfile.TemporaryDirectory() as d:
        w, path, out = start_render(d)
        first = read(out)
        os.remove(path)
        w.wait_line(r"was removed; waiting for it to come back")
        check(read(out) == first, "the removal touched the output")
        write_in_place(path, scene(150))
        w.wait_line(WROTE, 2)
        check(read(out) != first, "the re-created scene did not render")
        check(w.stop() == 0, "SIGINT did not end render --watch with exit 0:\n" + w.log())


@case
def render_signals_end_cleanly():
    """SIGINT and SIGTERM end the watch with exit 0 and a line saying so, the output complete
    and no temporary file left beside it."""
    for sig, name in ((signal.SIGINT, "SIGINT"), (signal.SIGTERM, "SIGTERM")):
        with tempfile.TemporaryDirectory() as d:
            w, path, out = start_render(d)
            code = w.stop(sig)
            check(code == 0, f"{name}: exit {code}, expected 0:\n" + w.log())
            check(f"stopped watching {path} ({name})" in w.log(), w.log())
            check(sorted(os.listdir(d)) == ["out.png", "watched.json"],
                  f"{name}: files left: {sorted(os.listdir(d))}")
            check(png_pixels(out)[:2] == (160, 90), "the output is not a complete 160x90 PNG")


# --- view --watch ----------------------------------------------------------------------------

def split(path, width=240):
    """The figure and the panel (to its right) of a viewer screenshot, as rows of bytes."""
    _, _, rows = png_pixels(path)
    return [r[:4 * width] for r in rows], [r[4 * width:] for r in rows]


@case
def view_follows_saves():
    """The headless viewer, told by its script to wait for reloads: a save in place, a broken
    save by rename (the last good figure stays, the panel shows the error, stderr names file,
    line and column), deletion and re-creation. The value typed into a control survives every
    reload; the edited default of the other parameter shows; the export at the end is `rotviz
    render` of the last file with the typed value."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "watched.json")
        write_in_place(path, scene(30))
        shots = [os.path.join(d, f"s{i}.png") for i in range(4)]
        export = os.path.join(d, "export.png")
        steps = [{"type": "tilt", "text": "0.5"}, {"frames": 1}, {"screenshot": shots[0]}]
        for s in shots[1:]:
            steps += [{"wait_reload": WAIT * 1000}, {"screenshot": s}]
        steps.append({"click": "Export PNG"})
        script = os.path.join(d, "steps.json")
        with open(script, "w") as f:
            json.dump(steps, f)
        w = Watcher("view", path, "--watch", "--headless", "--size", VIEW_SIZE, "--script", script,
                    "-o", export, "--save-scene", os.path.join(d, "saved.json"))

        def after(shot):
            wait_for(lambda: os.path.exists(shot) or w.proc.poll() is not None, shot)
            check(os.path.exists(shot), f"the viewer ended before {shot}:\n" + w.log())

        after(shots[0])
        write_in_place(path, scene(80))
        after(shots[1])
        write_by_rename(path, scene(10, broken=True))
        after(shots[2])
        os.remove(path)
        write_in_place(path, scene(140))
        code = w.proc.wait(timeout=WAIT)  # the script ends it
        w.reader.join(timeout=WAIT)
        check(code == 0, f"view --watch exit {code}:\n" + w.log())
        log = w.log()
        check(log.count("rotviz: reloaded " + path + " in ") == 2, "expected two reloads:\n" + log)
        errors = [l for l in w.lines if "malformed JSON" in l]
        check(len(errors) == 1 and path in errors[0] and "line 3" in errors[0]
              and "column" in errors[0] and "showing the last good figure" in errors[0],
              "the broken save is not one line with file, line and column:\n" + log)
        (f0, _), (f1, p1), (f2, p2), (f3, p3) = (split(s) for s in shots)
        check(f1 != f0, "the save in place did not change the figure")
        check(f2 == f1, "the broken save changed the figure (the last good one must stay)")
        check(p2 != p1, "the broken save did not show in the panel")
        check(f3 not in (f1, f0), "the re-created file did not change the figure")
        check(p3 != p2, "the error stayed in the panel after a good save")
        ref = os.path.join(d, "ref.png")
        expect_ok("render", path, "--set", "tilt=0.5", "--size", VIEW_SIZE, "-q", "-o", ref)
        check(same_pixels(export, ref),
              "after the reloads the export is not the last file with the typed tilt=0.5")


@case
def watch_option_errors():
    """Bad input of --watch and wait_reload: one line, exit 2, nothing written."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "watched.json")
        write_in_place(path, scene(30))
        out = os.path.join(d, "out.png")
        for args, words in [
                (("render", "rotating-frame", "--watch", "-o", out), ("preset",)),
                (("render", os.path.join(d, "missing.json"), "--watch", "-o", out),
                 ("no such file",)),
                (("render", os.path.join(d, "no", "dir.json"), "--watch"), ("no such file",)),
                (("render", path, "--watch", "--frames", "0:3", "-o", d), ("--watch",)),
                (("render", path, "--watch", "--sheet", "0,1", "-o", out), ("--watch",)),
                (("render", path, "--watch", "-o", os.path.join(d, "out.mp4")), ("video",)),
                (("render", path, "--watch", "-o", os.path.join(d, "out.jpg")), (".png",)),
                (("render", path, "--watch", "--size", "0x0", "-o", out), ("0x0",)),
                (("render", "--from-png", out, "--watch"), ("--watch",)),
                (("view", "rotating-frame", "--watch", "--headless", "--screenshot", out),
                 ("preset",)),
        ]:
            expect_one_line_error(*args, code=2, contains=words)
        check(sorted(os.listdir(d)) == ["watched.json"], f"files written: {os.listdir(d)}")
        script = os.path.join(d, "steps.json")
        for steps, flags, words in [
                ([{"wait_reload": 1000}], (), ("step 1", "--watch")),
                ([{"wait_reload": -1}], ("--watch",), ("wait_reload", "[0, 600000]")),
                ([{"wait_reload": 1.5}], ("--watch",), ("wait_reload",)),
                ([{"wait_reload": 10**7}], ("--watch",), ("wait_reload",)),
                ([{"wait_reload": 100}], ("--watch",), ("step 1", "not saved within 100 ms")),
        ]:
            with open(script, "w") as f:
                json.dump(steps, f)
            expect_one_line_error("view", path, *flags, "--headless", "--size", SIZE,
                                  "--script", script, code=2, contains=words)


# --- The tutorial ----------------------------------------------------------------------------

@case
def tutorial_scenes_render():
    """Every scene file of docs/tutorial.md (examples/tutorial/) renders, and the tutorial names
    each of them: the tutorial stays true as the format moves. The last step also renders as an
    animation (three frames)."""
    tutorial = os.path.join(cli_test.SOURCE, "docs", "tutorial.md")
    with open(tutorial) as f:
        text = f.read()
    folder = os.path.join(cli_test.SOURCE, "examples", "tutorial")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".json"))
    check(len(files) >= 3, f"expected the tutorial's steps in {folder}: {files}")
    named = set(re.findall(r"examples/tutorial/([\w.-]+\.json)", text))
    check(named == set(files), f"the tutorial names {sorted(named)}, the folder holds {files}")
    with tempfile.TemporaryDirectory() as d:
        for name in files:
            out = os.path.join(d, name[:-5] + ".png")
            expect_ok("render", os.path.join(folder, name), "--size", SIZE, "-q", "-o", out)
            check(png_pixels(out)[:2] == (160, 90), f"{name}: not a 160x90 figure")
        frames = os.path.join(d, "frames")
        expect_ok("render", os.path.join(folder, files[-1]), "--size", SIZE, "--frames", "0:3",
                  "-q", "-o", frames)
        check(sorted(os.listdir(frames)) == [f"frame_{i:05d}.png" for i in range(3)],
              f"animation frames: {sorted(os.listdir(frames))}")


if __name__ == "__main__":
    sys.exit(cli_test.main(cli_test.CASES, __doc__))
