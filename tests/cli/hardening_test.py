#!/usr/bin/python3
"""CLI tests of issue 31, items 4-11 (docs/hardening.md): what a manifest may reach (its folder,
symbolic links resolved, --allow-outside), what error messages quote, paths with control
characters, terminal output, XML and LaTeX writers, and files as users expect (modes, the PNG
record's path, long names, --fps, --resume's temporaries).

Usage: hardening_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases)
"""
import json
import os
import re
import stat
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import cli_test
from cli_test import case, check, describe, expect_ok, expect_one_line_error, run

CASES = cli_test.CASES
CASES.clear()  # only this file's cases

TINY = "32x18"


def run_bytes(*args, cwd=None, umask=None, timeout=120):
    """rotviz with stdout and stderr as bytes (a terminal would receive them as they are)."""
    def set_umask():
        if umask is not None:
            os.umask(umask)
    p = subprocess.run([cli_test.ROTVIZ, *args], capture_output=True, cwd=cwd, timeout=timeout,
                       preexec_fn=set_umask)
    return p.returncode, p.stdout, p.stderr


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)
    return path


def manifest(directory, figures, name="m.json", **top):
    return write(os.path.join(directory, name), json.dumps(dict({"figures": figures}, **top)))


def figure(**fields):
    return dict({"name": "a", "scene": "rotating-frame", "size": TINY}, **fields)


def tree(directory):
    """Every path under `directory` with its bytes (None for a directory or a link)."""
    result = {}
    for root, dirs, files in os.walk(directory):
        for name in dirs + files:
            path = os.path.join(root, name)
            if os.path.isfile(path) and not os.path.islink(path):
                with open(path, "rb") as f:
                    result[os.path.relpath(path, directory)] = f.read()
            else:
                result[os.path.relpath(path, directory)] = None
    return result


def terminal_safe(data, what):
    """No byte a terminal acts on: no C0 control but newline, no DEL, no C1 (as UTF-8 or raw)."""
    for i, b in enumerate(data):
        check(b == 0x0A or (0x20 <= b < 0x7F) or b >= 0x80,
              f"{what}: control byte 0x{b:02x} at {i}: {data!r}")
    text = data.decode("utf-8")  # strict: valid UTF-8
    for c in text:
        check(not (0x80 <= ord(c) <= 0x9F), f"{what}: C1 control U+{ord(c):04X}: {text!r}")
    return text


def scene_file(path, **fields):
    scene = dict({"name": "s", "title": "plain", "elements": [{"type": "frame"}]}, **fields)
    return write(path, json.dumps(scene))


# --- Item 4: the report directory -----------------------------------------------------------

@case
def report_directory_link_cannot_leave_the_folder():
    with tempfile.TemporaryDirectory() as d:
        repo, victim = os.path.join(d, "repo"), os.path.join(d, "outside", "victim")
        write(os.path.join(victim, "index.html"), "the victim's page")
        path = manifest(repo, [figure()])
        os.symlink("../outside/victim", os.path.join(repo, "rotviz-report"))
        before = tree(os.path.join(d, "outside"))
        expect_one_line_error("test", path, code=2,
                              contains=("rotviz-report", "leads outside the manifest's folder",
                                        "--allow-outside"))
        check(tree(os.path.join(d, "outside")) == before,
              f"written outside: {sorted(tree(os.path.join(d, 'outside')))}")
        # A link to figures/ inside a report is refused too (a user-given report directory).
        report = os.path.join(d, "report")
        os.makedirs(report)
        os.symlink(victim, os.path.join(report, "figures"))
        expect_one_line_error("test", path, "--report", report, code=2,
                              contains=("figures", "symbolic link"))
        check(tree(os.path.join(d, "outside")) == before, "written through report/figures")
        # A link that stays inside the folder is followed.
        os.remove(os.path.join(repo, "rotviz-report"))
        os.makedirs(os.path.join(repo, "real-report"))
        os.symlink("real-report", os.path.join(repo, "rotviz-report"))
        code, out, err = run("test", path)
        check(code == 1, describe(("test", path), code, out, err))  # the golden is missing
        check(os.path.isfile(os.path.join(repo, "real-report", "index.html")), "no report")


# --- Item 5: only the command line widens what a manifest reaches ----------------------------

@case
def only_the_command_line_allows_outside():
    with tempfile.TemporaryDirectory() as d:
        repo, shared = os.path.join(d, "repo"), os.path.join(d, "shared")
        os.makedirs(shared)
        secret = write(os.path.join(d, "secret.png"), b"\x89PNG not yours")
        # The manifest key is gone, and says where it went.
        path = manifest(repo, [figure(golden=secret)], allow_golden_outside=True)
        expect_one_line_error("test", path, code=2,
                              contains=("allow_golden_outside", "--allow-outside DIR"))
        # Outside by an absolute path, by .., through a link to a directory or to a file.
        os.symlink(shared, os.path.join(repo, "goldens"))
        os.symlink(secret, os.path.join(repo, "g.png"))
        for golden in (secret, "../secret.png", "goldens/a.png", "g.png", "sub/../../secret.png"):
            path = manifest(repo, [figure(golden=golden)])
            expect_one_line_error("test", path, code=2,
                                  contains=("golden", "leads outside the manifest's folder",
                                            "--allow-outside"))
        for scene in ("../s.json", os.path.join(d, "s.json"), "link.json"):
            scene_file(os.path.join(d, "s.json"))
            if not os.path.lexists(os.path.join(repo, "link.json")):
                os.symlink(os.path.join(d, "s.json"), os.path.join(repo, "link.json"))
            path = manifest(repo, [figure(scene=scene)])
            expect_one_line_error("test", path, code=2,
                                  contains=("scene", "leads outside the manifest's folder"))
        check(not os.listdir(shared), "written outside")
        # --allow-outside: the golden in shared/ through the link, written by --update there.
        path = manifest(repo, [figure(golden="goldens/a.png")])
        code, out, err = run("test", path, "--allow-outside", shared, "--update")
        check(code == 0, describe(("test", path, "--update"), code, out, err))
        check(os.listdir(shared) == ["a.png"], f"shared: {os.listdir(shared)}")
        code, out, err = run("test", path, "--allow-outside", shared)
        check(code == 0 and "PASS" in out, describe(("test", path), code, out, err))
        # Without the flag the same manifest is refused, though the golden exists.
        expect_one_line_error("test", path, code=2, contains=("leads outside",))
        # A scene beside the manifest, and one through a link inside the folder, are fine.
        scene_file(os.path.join(repo, "scenes", "s.json"))
        os.symlink("scenes", os.path.join(repo, "alias"))
        path = manifest(repo, [figure(name="b", scene="scenes/s.json", golden="own/b.png"),
                               figure(name="c", scene="alias/s.json", golden="own/c.png")])
        code, out, err = run("test", path, "--update")
        check(code == 0, describe(("test", path, "--update"), code, out, err))


# --- Item 6: errors about a file quote none of its bytes until it parsed as JSON --------------

@case
def errors_never_quote_a_file_that_is_not_json():
    with tempfile.TemporaryDirectory() as d:
        secret = b'"AKIA-SECRET-LINE-ONE\nsecond-secret-line\n'
        repo = os.path.join(d, "repo")
        write(os.path.join(repo, "keys.json"), secret)
        path = manifest(repo, [figure(scene="keys.json")])
        err = expect_one_line_error("test", path, code=2, contains=("keys.json", "line 1"))
        check("AKIA" not in err and "SECRET" not in err, f"quoted: {err!r}")
        # The manifest itself, and a scene given to render, the same.
        bad = write(os.path.join(d, "m.json"), b"AKIA-SECRET-KEY =\n")
        for args in (("test", bad), ("render", os.path.join(repo, "keys.json"), "-o",
                                     os.path.join(d, "x.png"))):
            err = expect_one_line_error(*args, code=2, contains=("malformed JSON at line 1",))
            check("AKIA" not in err and "SECRET" not in err, f"quoted: {err!r}")


# --- Item 7: no NUL or control character in a path ------------------------------------------

@case
def paths_with_control_characters_are_refused():
    with tempfile.TemporaryDirectory() as d:
        for field, value in (("scene", "/etc/passwd\u0000.json"), ("scene", "a\u0000.json"),
                             ("golden", "goldens/a\u0000.png"), ("golden", "a\u001b[2K.png"),
                             ("golden", "a\r\n.png"), ("golden", "a\u009b.png"),
                             ("scene", "s\u007f.json")):
            path = manifest(d, [figure(**{field: value})])
            code, out, err = run_bytes("test", path)
            text = terminal_safe(err, f"{field} {value!r}")
            check(code == 2 and text.count("\n") == 1 and "control character" in text and
                  field in text, f"{field} {value!r}: exit {code}, {text!r}")
            check("root:" not in text, "read /etc/passwd")


# --- Item 8: terminal output ----------------------------------------------------------------

@case
def terminal_output_is_escaped():
    with tempfile.TemporaryDirectory() as d:
        osc52 = "\u001b]52;c;ZWNobyBwd25lZA==\u0007"
        s = scene_file(os.path.join(d, "s.json"),
                       title="T" + osc52 + "\u009b2J\r fake",
                       description="first line\n\u001b[2Jsecond\u009d0;title\u009c line\u202e",
                       parameters=[{"name": "p", "type": "choice", "default": "a\u001b[1m",
                                    "choices": ["a\u001b[1m", "b"], "description": "x\u0085y"}])
        code, out, err = run_bytes("describe", s)
        check(code == 0, f"describe: exit {code}: {err!r}")
        text = terminal_safe(out, "describe")
        for shown in ("\\x1b]52;c;", "\\u009b2J", "\\x0d fake", "\\u009d0;title", "\\u202e",
                      "\\u0085"):
            check(shown in text, f"describe: {shown!r} missing: {text!r}")
        check("first line\n" in text and "\n\\x1b[2Jsecond" in text, f"lines: {text!r}")
        # A FAIL line of `rotviz test`: a golden name with a bidirectional override (a path may
        # hold one) is shown escaped; with ESC, CR or LF the manifest is refused in one line.
        path = manifest(d, [figure(golden="x\u202e.png")])
        code, out, err = run_bytes("test", path)
        text = terminal_safe(out, "test")
        check(code == 1 and "x\\u202e.png" in text, f"exit {code}: {text!r} {err!r}")
        path = manifest(d, [figure(golden="goldens/\u001b]0;pwned\u0007\r\u001b[2KPASS a\n.png")])
        code, out, err = run_bytes("test", path)
        terminal_safe(out + err, "test")
        check(code == 2 and b"PASS" not in out, f"exit {code}: {out!r} {err!r}")


# --- Item 9: XML ----------------------------------------------------------------------------

@case
def xml_writers_drop_what_xml_forbids():
    with tempfile.TemporaryDirectory() as d:
        hostile = "T\ufffe\uffff\ufdd0\U0001fffe\u0085\u007f\u0001 end"
        s = scene_file(os.path.join(d, "s.json"), title=hostile, show_title=True,
                       elements=[{"type": "frame"},
                                 {"type": "label", "at": [0, 0, 1], "text": "L\uffff\u0086x"}])
        svg = os.path.join(d, "f.svg")
        expect_ok("render", s, "-o", svg, "--size", "160x90", "-q")
        p = subprocess.run(["xmllint", "--noout", svg], capture_output=True, text=True)
        check(p.returncode == 0, "xmllint rejects the SVG: " + p.stderr[:500])
        p = subprocess.run(["rsvg-convert", "-o", os.path.join(d, "f.png"), svg],
                           capture_output=True, text=True)
        check(p.returncode == 0, "rsvg-convert rejects the SVG: " + p.stderr[:500])
        text = ET.parse(svg).getroot()
        check(any("end" in (t.text or "") for t in text.iter("{http://www.w3.org/2000/svg}text")),
              "the title's text is gone")
        # junit.xml and index.html of a golden named with non-characters.
        path = manifest(d, [figure(golden="g\uffff\ufffe.png",
                                   description="d\ufffe\u0085")])
        code, out, err = run("test", path)
        check(code == 1, describe(("test", path), code, out, err))
        junit = os.path.join(d, "rotviz-report", "junit.xml")
        p = subprocess.run(["xmllint", "--noout", junit], capture_output=True, text=True)
        check(p.returncode == 0, "xmllint rejects junit.xml: " + p.stderr[:500])
        ET.parse(junit)
        html = open(os.path.join(d, "rotviz-report", "index.html"), encoding="utf-8").read()
        check(not re.search("[\ufffe\uffff\ufdd0-\ufdef\u0080-\u009f]", html),
              "index.html holds a non-character or C1 control")


# --- Item 10: LaTeX -------------------------------------------------------------------------

@case
def latex_overlay_compiles_whatever_the_text():
    with tempfile.TemporaryDirectory() as d:
        s = scene_file(os.path.join(d, "s.json"),
                       title="Title\n\nafter a blank line \u007f\u0001 ~^<>|\\ {{x}}_%#&$ \r\t\f end",
                       show_title=True,
                       elements=[{"type": "frame"},
                                 {"type": "label", "at": [0, 0, 1],
                                  "text": "a\\^b x^2 \u007f\u0001\n\nc ~ <>| \\_ \\' \\\\ \u00e9"},
                                 {"type": "label", "at": [1, 0, 0], "text": "\\^^\\^ ^{{A}}R_{{B}} {{}}"}])
        pdf = os.path.join(d, "fig.pdf")
        expect_ok("render", s, "-o", pdf, "--latex", "-q", "--size", "320x180")
        tex = open(os.path.join(d, "fig.pdf_tex"), "rb").read()
        for b in tex:
            check(b in (0x0A,) or 0x20 <= b < 0x7F, f"the overlay holds byte 0x{b:02x}")
        check(b"\n\n" not in tex, "a blank line in the overlay")
        doc = os.path.join(d, "doc.tex")
        write(doc, "\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{color}\n"
                   "\\pagestyle{empty}\n\\begin{document}\n\\input{fig.pdf_tex}\n\\end{document}\n")
        p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", doc],
                           cwd=d, capture_output=True, text=True, errors="replace", timeout=120)
        check(p.returncode == 0, "pdflatex failed:\n" + p.stdout[-2000:])
        # A PDF name \includegraphics would misread is refused before anything is written.
        expect_one_line_error("render", s, "-o", os.path.join(d, "a%b.pdf"), "--latex", code=2,
                              contains=("a%b.pdf", "includegraphics"))
        check(not os.path.exists(os.path.join(d, "a%b.pdf")), "the PDF was written")


# --- Item 11: files as users expect ---------------------------------------------------------

def mode(path):
    return stat.S_IMODE(os.stat(path).st_mode)


@case
def files_take_the_umask_and_keep_their_mode():
    with tempfile.TemporaryDirectory() as d:
        for umask, want in ((0o077, 0o600), (0o022, 0o644), (0o002, 0o664)):
            for ext in ("png", "svg"):
                out = os.path.join(d, f"u{umask:o}.{ext}")
                code, _, err = run_bytes("render", "rotating-frame", "--size", TINY, "-q", "-o",
                                         out, umask=umask)
                check(code == 0, err)
                check(mode(out) == want, f"umask {umask:o}: {out} is {mode(out):o}, not {want:o}")
        out = os.path.join(d, "kept.png")
        write(out, b"old")
        os.chmod(out, 0o640)
        code, _, err = run_bytes("render", "rotating-frame", "--size", TINY, "-q", "-o", out,
                                 umask=0o022)
        check(code == 0 and mode(out) == 0o640, f"overwritten: {mode(out):o} {err!r}")
        sequence = os.path.join(d, "seq")
        code, _, err = run_bytes("render", "rotating-frame", "--size", TINY, "-q", "--frames",
                                 "0:2", "-o", sequence, umask=0o027)
        check(code == 0, err)
        for name in os.listdir(sequence):
            check(mode(os.path.join(sequence, name)) == 0o640, f"{name}: not 0640")


def record_origin(png):
    data = open(png, "rb").read()
    i = data.index(b"rotviz:scene\x00")
    end = data.index(b"IDAT") - 8
    text = data[i + len(b"rotviz:scene") + 5:end].decode("utf-8")
    return json.loads(text[:text.rindex("}") + 1])["origin"]


@case
def png_record_holds_no_absolute_path():
    with tempfile.TemporaryDirectory() as d:
        s = scene_file(os.path.join(d, "home", "author", "work", "s.json"))
        out = os.path.join(d, "public", "f.png")
        expect_ok("render", s, "--size", TINY, "-q", "-o", out)
        check(record_origin(out) == "s.json", f"origin {record_origin(out)!r}")
        expect_ok("render", s, "--size", TINY, "-q", "-o", out, "--record-paths")
        check(record_origin(out) == os.path.realpath(s) or record_origin(out) == s,
              f"--record-paths: origin {record_origin(out)!r}")
        # A scene below the PNG's directory: its path relative to it.
        out = os.path.join(d, "home", "f.png")
        expect_ok("render", s, "--size", TINY, "-q", "-o", out)
        check(record_origin(out) == "author/work/s.json", f"origin {record_origin(out)!r}")
        # --from-png still renders the same figure (the scene is in the record, not its path).
        again = os.path.join(d, "again.png")
        expect_ok("render", "--from-png", out, "-o", again, "-q")
        check(cli_test.png_pixels(again) == cli_test.png_pixels(out), "--from-png differs")


@case
def long_names_bounded_fps_and_resume_cleans_its_temporaries():
    with tempfile.TemporaryDirectory() as d:
        for length in (247, 250, 255):
            out = os.path.join(d, "x" * (length - 4) + ".png")
            expect_ok("render", "rotating-frame", "--size", TINY, "-q", "-o", out)
            check(os.path.isfile(out), f"{length} bytes: not written")
        check(sorted(f for f in os.listdir(d) if f.startswith(".")) == [], "temporaries left")
        for fps in ("1e-300", "0.001", "241", "nan"):
            err = expect_one_line_error("render", "rotating-frame", "--size", TINY, "--fps", fps,
                                        "-o", os.path.join(d, "v.mp4"), code=2,
                                        contains=("--fps",))
            check("[0.01, 240]" in err, f"the range is not said: {err!r}")
        check(not os.path.exists(os.path.join(d, "v.mp4")), "a video was written")
        # --resume removes the temporaries a killed run left beside its range's frames, only those.
        seq = os.path.join(d, "seq")
        os.makedirs(seq)
        stale = [".frame_00001.png.Ab3xYz", ".frame_00002.png.000000"]
        kept = [".frame_00009.png.Ab3xYz", ".frame_00001.png.Ab3xY", ".frame_00001.png.Ab3-Yz",
                ".other.png.Ab3xYz", "notes.txt", "frame_00000.png.Ab3xYz"]
        for name in stale + kept:
            write(os.path.join(seq, name), b"x")
        expect_ok("render", "rotating-frame", "--size", TINY, "--frames", "0:3", "-o", seq,
                  "--resume", "-q")
        left = set(os.listdir(seq))
        check(not left & set(stale), f"stale temporaries kept: {sorted(left & set(stale))}")
        check(set(kept) <= left, f"removed other files: {sorted(set(kept) - left)}")
        check({"frame_00000.png", "frame_00001.png", "frame_00002.png"} <= left, sorted(left))


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
