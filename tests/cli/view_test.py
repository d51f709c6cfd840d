#!/usr/bin/python3
"""CLI tests of `rotviz view` (issue 6, items 3-5): scripts drive the real ImGui widgets off
screen; Export PNG equals `rotviz render`; Save scene renders what was on screen; the windowed
viewer runs under Xvfb.

Usage: view_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases too)
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import cli_test
from cli_test import case, check, expect_ok, expect_one_line_error, png_header, png_pixels

SIZE = "480x270"  # the figure; the panel (360 px at least) is beside it


def script(d, steps):
    path = os.path.join(d, "steps.json")
    with open(path, "w") as f:
        json.dump(steps, f)
    return path


def view(d, preset, steps, *extra):
    export, saved = os.path.join(d, "export.png"), os.path.join(d, "saved.json")
    expect_ok("view", preset, "--headless", "--size", SIZE, "--script", script(d, steps),
              "-o", export, "--save-scene", saved, *extra)
    return export, saved


def same_pixels(a, b):
    code, out, err = cli_test.run("diff", a, b)
    return code == 0 and "identical pixels: yes" in out


@case
def export_equals_render():
    """Export PNG, untouched, is `rotviz render` of the same parameters (the viewer turns the
    readout on) at the figure's size and the still frame."""
    with tempfile.TemporaryDirectory() as d:
        export, _ = view(d, "euler-gimbal", [{"click": "Export PNG"}])
        ref = os.path.join(d, "ref.png")
        expect_ok("render", "euler-gimbal", "--set", "readout=true", "--size", SIZE, "-q",
                  "-o", ref)
        check(png_header(export)[:2] == (480, 270), f"export is {png_header(export)[:2]}")
        check(same_pixels(export, ref), "Export PNG differs from rotviz render")


@case
def typing_the_singular_value_changes_the_figure():
    """Typing 0 into the gimbal's `distance` control (ctrl+click text entry) makes the middle
    angle singular: the export equals render with distance=0 (whose readout warns of gimbal
    lock), and the window changed."""
    with tempfile.TemporaryDirectory() as d:
        before, after = os.path.join(d, "before.png"), os.path.join(d, "after.png")
        export, _ = view(d, "euler-gimbal", [
            {"screenshot": before}, {"type": "distance", "text": "0"}, {"frames": 1},
            {"screenshot": after}, {"click": "Export PNG"}])
        ref = os.path.join(d, "ref.png")
        expect_ok("render", "euler-gimbal", "--set", "readout=true", "--set", "distance=0",
                  "--size", SIZE, "-q", "-o", ref)
        check(same_pixels(export, ref), "after typing 0 the export is not distance=0")
        check(png_pixels(before) != png_pixels(after), "typing 0 did not change the window")
        width, height = png_header(after)[:2]
        check(width >= 480 + 360 and height == 270, f"window {width}x{height}")


@case
def dragging_the_view_turns_the_camera():
    """A drag of (120, 30) pixels on the 3D view turns the camera by 0.5° a pixel at 720 rows
    (here 270 rows: 4/3° a pixel): azimuth −160°, elevation +40° from the preset's; the saved
    scene renders exactly the exported figure."""
    with tempfile.TemporaryDirectory() as d:
        export, saved = view(d, "rotating-frame", [
            {"drag": "3D view", "dx": 120, "dy": 30}, {"click": "Export PNG"},
            {"click": "Save scene"}])
        camera = json.load(open(saved))["camera"]
        per_pixel = 0.5 * 720 / 270
        az = math.remainder(math.radians(40 - 120 * per_pixel), 2 * math.pi)
        check(abs(camera["azimuth"] - az) < 1e-6, f"azimuth {camera['azimuth']}, expected {az}")
        el = math.radians(22 + 30 * per_pixel)
        check(abs(camera["elevation"] - el) < 1e-6, f"elevation {camera['elevation']}, expected {el}")
        again = os.path.join(d, "again.png")
        expect_ok("render", saved, "--size", SIZE, "-q", "-o", again)
        check(same_pixels(export, again), "the saved scene does not render the exported figure")


@case
def play_and_scrub():
    """Space plays (the frame advances), the frame slider scrubs."""
    with tempfile.TemporaryDirectory() as d:
        a, b = os.path.join(d, "a.png"), os.path.join(d, "b.png")
        view(d, "rotating-frame", [{"screenshot": a}, {"key": "Space"}, {"frames": 5},
                                   {"key": "Space"}, {"screenshot": b}])
        check(png_pixels(a) != png_pixels(b), "playing did not move the figure")
        export, _ = view(d, "rotating-frame", [{"type": "frame", "text": "7"},
                                               {"click": "Export PNG"}])
        ref = os.path.join(d, "ref.png")
        expect_ok("render", "rotating-frame", "--frame", "7", "--set", "readout=true", "--size",
                  SIZE, "-q", "-o", ref)
        check(same_pixels(export, ref), "the frame slider did not go to frame 7")


@case
def script_errors():
    """A label not on screen lists the visible ones; malformed steps name the step."""
    with tempfile.TemporaryDirectory() as d:
        err = expect_one_line_error("view", "rotating-frame", "--headless", "--size", SIZE,
                                    "--script", script(d, [{"click": "Nope"}]), code=2)
        check("'Nope'" in err and "'Export PNG'" in err and "'axis'" in err, err)
        for steps, words in [({"frames": 1}, ("array",)), ([{"jump": 1}], ("step 1", "jump")),
                             ([{"frames": -1}], ("step 1", "frames")),
                             ([{"key": "F13"}], ("F13", "Space")),
                             ([{"screenshot": "x.jpg"}], (".png",))]:
            expect_one_line_error("view", "rotating-frame", "--headless", "--script",
                                  script(d, steps), contains=words, code=2)
        expect_one_line_error("view", "rotating-frame", "--headless", contains=("--script",),
                              code=2)
        expect_one_line_error("view", "rotating-frame", "--headless", "--script",
                              os.path.join(d, "missing.json"), contains=("missing.json",), code=2)


@case
def screenshot_without_script():
    with tempfile.TemporaryDirectory() as d:
        shot = os.path.join(d, "shot.png")
        expect_ok("view", "exp-map-sphere", "--headless", "--size", SIZE, "--screenshot", shot)
        width, height = png_header(shot)[:2]
        check(width >= 480 + 360 and height == 270, f"screenshot {width}x{height}")


@case
def windowed_under_xvfb():
    """The SDL2 window under Xvfb runs a script and exits (skipped where xvfb-run is missing)."""
    if shutil.which("xvfb-run") is None:
        print("SKIP: xvfb-run is not installed (Debian package xvfb)")
        return
    with tempfile.TemporaryDirectory() as d:
        shot = os.path.join(d, "window.png")
        p = subprocess.run(["xvfb-run", "-a", cli_test.ROTVIZ, "view", "rotating-frame", "--size",
                            SIZE, "--script", script(d, [{"frames": 3}, {"screenshot": shot}])],
                           capture_output=True, text=True, timeout=120)
        check(p.returncode == 0, f"exit {p.returncode}: {p.stderr}")
        check(png_header(shot)[:2][1] == 270, "no window screenshot")


@case
def idle_window_sleeps():
    """The SDL2 window draws no frame while nothing changes (issue 29): with ROTVIZ_VIEW_TRACE
    it says how many frames it has drawn each time it starts to sleep on its events; over 2 s of
    idling under Xvfb it draws none (a count, not a CPU time: load slows it, never adds frames),
    and a save of the watched file wakes it for a few frames, after which it sleeps again.
    Skipped where Xvfb is missing."""
    if shutil.which("Xvfb") is None:
        print("SKIP: Xvfb is not installed (Debian package xvfb)")
        return
    import queue
    import re
    import signal
    import threading
    import time
    wait = 90  # seconds: the longest one step may take on a loaded machine
    with tempfile.TemporaryDirectory() as d:
        scene_path = os.path.join(d, "idle.json")
        with open(scene_path, "w") as f:
            json.dump({"name": "idle", "title": "Idle", "elements": [{"type": "frame"}]}, f)
        read_fd, write_fd = os.pipe()
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-nolisten", "tcp",
                                 "-screen", "0", "1024x768x24"], pass_fds=(write_fd,),
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        try:
            with os.fdopen(read_fd) as f:
                display = f.readline().strip()
            check(display.isdigit(), f"Xvfb gave no display: {display!r}")
            env = dict(os.environ, DISPLAY=":" + display, ROTVIZ_VIEW_TRACE="1")
            viewer = subprocess.Popen(
                [cli_test.ROTVIZ, "view", scene_path, "--watch", "--size", "160x90",
                 "-o", os.path.join(d, "e.png"), "--save-scene", os.path.join(d, "s.json")],
                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            lines = queue.Queue()
            threading.Thread(target=lambda: [lines.put(l) for l in viewer.stderr], daemon=True).start()
            seen = []

            def next_line(timeout):
                try:
                    line = lines.get(timeout=timeout)
                except queue.Empty:
                    return None
                seen.append(line)
                return line

            def asleep_after(timeout):
                """The count of the next 'waiting for events' line (None if none came)."""
                deadline = time.monotonic() + timeout
                while time.monotonic() < deadline:
                    line = next_line(deadline - time.monotonic())
                    m = line and re.match(r"rotviz: view: (\d+) frames drawn; waiting for events$", line)
                    if m:
                        return int(m.group(1))
                return None
            try:
                first = asleep_after(wait)
                check(first is not None and first >= 1, f"the window never went to sleep: {seen}")
                # Idle: no line at all (each drawn frame would end in another 'waiting' line).
                line = next_line(2.0)
                check(line is None, f"the idle window woke up: {line!r}")
                # A save wakes it: it reloads, draws a few frames, and sleeps again.
                with open(scene_path, "w") as f:
                    json.dump({"name": "idle", "title": "Saved", "elements": [{"type": "frame"}]}, f)
                again = asleep_after(wait)
                check(again is not None and any("reloaded" in l for l in seen),
                      f"no reload and sleep after the save: {seen}")
                check(1 <= again - first <= 10, f"{again - first} frames for one save: {seen}")
                check(next_line(1.0) is None, f"awake after the reload: {seen}")
            finally:
                viewer.send_signal(signal.SIGTERM)
                code = viewer.wait(timeout=wait)
            check(code == 0, f"the viewer ended with {code} on SIGTERM: {seen}")
        finally:
            xvfb.terminate()
            xvfb.wait(timeout=wait)


if __name__ == "__main__":
    sys.exit(cli_test.main())
