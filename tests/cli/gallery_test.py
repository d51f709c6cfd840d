#!/usr/bin/python3
"""CLI tests of `rotviz gallery` (issue 8, item 2) and of every preset (item 3): the gallery
writes each preset's still, a GIF and an MP4 of each animated one (ffprobed) and an index that
links them all; every preset renders at two sizes.

Usage: gallery_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases too)
"""
import json
import os
import re
import subprocess
import sys
import tempfile

import cli_test
from cli_test import case, check, expect_ok, png_header


def presets():
    out, _ = expect_ok("list")
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def frame_count(name):
    out, _ = expect_ok("describe", name)
    m = re.search(r"timeline: (\d+) frames? at", out)
    check(m is not None, "describe gives no frame count:\n" + out)
    return int(m.group(1))


def probe(path):
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries", "stream=nb_read_frames,width,height,pix_fmt", "-of",
                        "json", path], capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, f"ffprobe {path}: {p.stderr}")
    return json.loads(p.stdout)["streams"][0]


@case
def gallery_writes_everything():
    with tempfile.TemporaryDirectory() as d:
        # Every preset's animations: about a minute, more than two under the sanitizers.
        _, err = expect_ok("gallery", "-o", d, "--size", "320x180", "--animation-size", "96x54",
                           timeout=540)
        check("index.html" in err and " s" in err, "no timing report:\n" + err)
        index = open(os.path.join(d, "index.html"), encoding="utf-8").read()
        for name in presets():
            check(png_header(os.path.join(d, name + ".png"))[:2] == (320, 180), name + ".png")
            check(f'src="{name}.png"' in index, f"index.html does not show {name}")
            # The vector figures: a PDF page of 320x180 px at 96 dpi (240x135 pt), an SVG.
            with open(os.path.join(d, name + ".pdf"), "rb") as f:
                check(b"/MediaBox [ 0 0 240 135 ]" in f.read(), name + ".pdf: not a 240x135 pt page")
            with open(os.path.join(d, name + ".svg"), encoding="utf-8") as f:
                check('viewBox="0 0 320 180"' in f.read(), name + ".svg: not a 320x180 figure")
            for ext in (".pdf", ".svg"):
                check(f'href="{name}{ext}"' in index, f"index.html does not link {name}{ext}")
            frames = frame_count(name)
            for ext, pix_fmt in ((".gif", "bgra"), (".mp4", "yuv420p")):
                path = os.path.join(d, name + ext)
                if frames == 1:
                    check(not os.path.exists(path), f"a still preset has {name}{ext}")
                    continue
                s = probe(path)
                check((s["width"], s["height"]) == (96, 54), f"{name}{ext}: {s}")
                check(int(s["nb_read_frames"]) == frames, f"{name}{ext}: {s}, expected {frames}")
                if ext == ".mp4":
                    check(s["pix_fmt"] == pix_fmt, f"{name}{ext}: {s}")
                check(f'href="{name}{ext}"' in index, f"index.html does not link {name}{ext}")
        leftovers = [f for f in os.listdir(d) if f.startswith(".")]
        check(not leftovers, f"temporary files left: {leftovers}")
        # The index depends on the presets alone, not on the sizes: it is renders/index.html.
        with open(os.path.join(cli_test.SOURCE, "renders", "index.html"), encoding="utf-8") as f:
            check(index == f.read(), "renders/index.html is not the index `rotviz gallery` "
                  "writes: regenerate renders/ with `build/rotviz gallery`")


@case
def every_preset_renders_at_two_sizes():
    with tempfile.TemporaryDirectory() as d:
        for name in presets():
            for size in ("320x180", "1280x720"):
                out = os.path.join(d, f"{name}-{size}.png")
                expect_ok("render", name, "--size", size, "-q", "-o", out)
                w, h = (int(x) for x in size.split("x"))
                check(png_header(out)[:2] == (w, h), f"{out} has the wrong size")


if __name__ == "__main__":
    sys.exit(cli_test.main())
