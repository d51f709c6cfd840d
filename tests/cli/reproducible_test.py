#!/usr/bin/python3
"""Every output is byte-reproducible (issue 28, item 1): each kind of file rotviz writes, made
twice by two processes running at the same time (so that anything they share — a cache, a
temporary name, the clock — would show), is the same bytes. And `renders/` in the repository
is what the binary makes (item 2).

Usage: reproducible_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner)
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

import cli_test
from cli_test import case, check

# Each output kind: the arguments after `rotviz`, with OUT standing for the output path inside a
# run's own directory (a file, or a directory for frame sequences and the gallery).
KINDS = {
    "still.png": ["render", "rotating-frame", "--size", "320x180", "-o", "OUT"],
    "still.svg": ["render", "euler-zyz", "--size", "320x180", "-o", "OUT"],
    "still.pdf": ["render", "euler-zyz", "--size", "320x180", "-o", "OUT"],
    "overlay.pdf": ["render", "axis-angle", "--size", "320x180", "--latex", "-o", "OUT"],
    "video.mp4": ["render", "rotating-frame", "--size", "96x54", "-o", "OUT"],
    "video.gif": ["render", "rotating-frame", "--size", "96x54", "-o", "OUT"],
    "video.webm": ["render", "rotating-frame", "--size", "96x54", "-o", "OUT"],
    "sheet.png": ["render", "euler-gimbal", "--sheet", "0:121:40", "--size", "96x54", "-o", "OUT"],
    "strip.png": ["render", "euler-gimbal", "--strip", "0,60,120", "--size", "96x54", "-o", "OUT"],
    "sequence": ["render", "exp-map-sphere", "--frames", "0:6", "--size", "96x54", "-o", "OUT"],
    "gallery": ["gallery", "--stills", "--size", "160x90", "-o", "OUT"],
}


def files_under(root):
    """{relative path: bytes} of every file below root (root itself when it is a file, plus the
    files beside it that the command wrote, e.g. a pdf_tex beside its PDF)."""
    out = {}
    base = root if os.path.isdir(root) else os.path.dirname(root)
    for dirpath, _, names in os.walk(base):
        for n in names:
            path = os.path.join(dirpath, n)
            with open(path, "rb") as f:
                out[os.path.relpath(path, base)] = f.read()
    return out


def twice_at_once(d, kind, args):
    """Runs the command for `kind` in two processes at the same time, each into its own
    directory; returns the files each wrote."""
    runs = []
    for i in (0, 1):
        run_dir = os.path.join(d, f"{kind}.{i}")
        os.mkdir(run_dir)
        out = os.path.join(run_dir, kind)
        runs.append((out, subprocess.Popen([cli_test.ROTVIZ, *[out if a == "OUT" else a for a in args],
                                            "-q"], stderr=subprocess.PIPE, text=True)))
    results = []
    for out, p in runs:
        _, err = p.communicate(timeout=300)
        check(p.returncode == 0, f"{kind}: exit {p.returncode}: {err}")
        results.append(files_under(out))
    return results


@case
def every_format_is_the_same_bytes_twice():
    with tempfile.TemporaryDirectory() as d:
        for kind, args in KINDS.items():
            a, b = twice_at_once(d, kind, args)
            check(a, f"{kind}: nothing written")
            check(sorted(a) == sorted(b), f"{kind}: files {sorted(a)} against {sorted(b)}")
            for name in a:
                check(a[name] == b[name], f"{kind}: {name} differs between two runs "
                      f"({len(a[name])} and {len(b[name])} bytes)")
        # The overlay's two files, and no date in a PDF unless SOURCE_DATE_EPOCH gives one.
        overlay = files_under(os.path.join(d, "overlay.pdf.0", "overlay.pdf"))
        check(sorted(overlay) == ["overlay.pdf", "overlay.pdf_tex"], f"overlay: {sorted(overlay)}")
        check(b"/CreationDate" not in overlay["overlay.pdf"], "a PDF without SOURCE_DATE_EPOCH "
              "has a /CreationDate")
        pdf = os.path.join(d, "dated.pdf")
        env = dict(os.environ, SOURCE_DATE_EPOCH="1700000000")
        cli_test.expect_ok(*KINDS["still.pdf"][:-1], pdf, "-q", env=env)
        with open(pdf, "rb") as f:
            check(b"/CreationDate (20231114221320Z)" in f.read(),
                  "SOURCE_DATE_EPOCH=1700000000 is not the PDF's creation date")
        cli_test.expect_one_line_error(*KINDS["still.pdf"][:-1], os.path.join(d, "bad.pdf"),
                                       env=dict(os.environ, SOURCE_DATE_EPOCH="yesterday"),
                                       contains=("SOURCE_DATE_EPOCH", "'yesterday'"))
        check(not os.path.exists(os.path.join(d, "bad.pdf")), "a PDF was written anyway")


def without_timings(text):
    text = re.sub(r'time="[0-9.]+"', 'time="T"', text)
    text = re.sub(r'timestamp="[0-9T:-]+"', 'timestamp="T"', text)
    return re.sub(r'"seconds": [0-9.e+-]+', '"seconds": T', text)


@case
def test_reports_are_the_same_bytes_twice():
    # Two `rotviz test` runs of the same suite at the same time (one figure failing, so the
    # report holds a difference image too): every report file equal but for the timings.
    manifest = ('{"defaults": {"size": "160x90"}, "figures": ['
                '{"name": "spin", "scene": "rotating-frame", "frame": 30},'
                '{"name": "gimbal", "scene": "euler-gimbal", "frames": [0, 120]}]}')
    with tempfile.TemporaryDirectory() as d:
        suites = []
        for i in (0, 1):
            suite = os.path.join(d, f"suite{i}")
            os.makedirs(os.path.join(suite, "goldens"))
            with open(os.path.join(suite, "m.json"), "w") as f:
                f.write(manifest)
            cli_test.expect_ok("test", os.path.join(suite, "m.json"), "--update", "-j", "1")
            suites.append(suite)
        # One golden of another frame in both suites alike: a failure with its diff image.
        other = os.path.join(d, "other.png")
        cli_test.expect_ok("render", "rotating-frame", "--frame", "60", "--size", "160x90", "-q",
                           "-o", other)
        for suite in suites:
            shutil.copy(other, os.path.join(suite, "goldens", "spin.png"))
        # Each from its own folder, so that the manifest's path (which the reports name) is
        # the same.
        procs = [subprocess.Popen([cli_test.ROTVIZ, "test", "m.json", "-j", "2"], cwd=s,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                 for s in suites]
        for p in procs:
            p.communicate(timeout=300)
            check(p.returncode == 1, f"rotviz test exited {p.returncode}, expected 1 (one failure)")
        a, b = (files_under(os.path.join(s, "rotviz-report")) for s in suites)
        check(sorted(a) == sorted(b), f"report files {sorted(a)} against {sorted(b)}")
        check(any(n.endswith(".diff.png") for n in a), f"no difference image in {sorted(a)}")
        for name in a:
            if name.endswith((".json", ".xml", ".html")):
                same = without_timings(a[name].decode()) == without_timings(b[name].decode())
            else:
                same = a[name] == b[name]
            check(same, f"report file {name} differs between two runs")


@case
def renders_are_what_the_binary_makes():
    # renders/ holds `rotviz gallery`'s stills (1920x1080, the default size) with their SVG and
    # PDF and the index. Made again, each PNG passes `rotviz diff` with no pixel beyond 3 levels
    # (the same renderer: nothing is allowed to differ), and the SVG and PDF are the same bytes;
    # the index is checked by gallery.gallery_writes_everything against a full gallery's.
    renders = os.path.join(cli_test.SOURCE, "renders")
    with tempfile.TemporaryDirectory() as d:
        cli_test.expect_ok("gallery", "--stills", "-q", "-o", d, timeout=600)
        # docs/timeline.md's strip, by the command written there.
        cli_test.expect_ok("render", os.path.join(cli_test.SOURCE, "examples", "timeline.json"),
                           "--strip", "0,30,60,90,120", "--size", "400x300", "--supersample", "2",
                           "-q", "-o", os.path.join(d, "timeline-strip.png"))
        made = sorted(n for n in os.listdir(d) if n.endswith((".png", ".svg", ".pdf")))
        committed = sorted(n for n in os.listdir(renders) if n.endswith((".png", ".svg", ".pdf")))
        check(made == committed, f"renders/ holds {committed}, the gallery makes {made}")
        stale = []
        for name in made:
            ours, theirs = os.path.join(d, name), os.path.join(renders, name)
            if name.endswith(".png"):
                code, out, err = cli_test.run("diff", ours, theirs, "--max-fraction", "0")
                if code != 0:
                    stale.append(f"{name}: " + "; ".join((out + err).strip().splitlines()[1:4]))
            else:
                with open(ours, "rb") as f, open(theirs, "rb") as g:
                    if f.read() != g.read():
                        stale.append(f"{name}: not the same bytes")
        check(not stale, "renders/ is not what the binary makes (regenerate it with "
              "`build/rotviz gallery`, look at every figure, and commit it):\n  " +
              "\n  ".join(stale))


if __name__ == "__main__":
    sys.exit(cli_test.main())
