#!/usr/bin/python3
"""CLI tests of rotviz: exit codes, one-line errors for bad input (issue 2, item 10), outputs.

Usage: cli_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
Only the standard library: PNG headers are read by hand, pixels decoded with zlib.
"""
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

ROTVIZ = SOURCE = None
CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(*args, cwd=None, timeout=120, env=None):
    p = subprocess.run([ROTVIZ, *args], capture_output=True, text=True, cwd=cwd, timeout=timeout,
                       env=None if env is None else {**os.environ, **env})
    return p.returncode, p.stdout, p.stderr


def describe(args, code, out, err):
    return f"rotviz {' '.join(args)} -> exit {code}\nstdout:\n{out}\nstderr:\n{err}"


def expect_ok(*args, cwd=None, timeout=120, env=None):
    code, out, err = run(*args, cwd=cwd, timeout=timeout, env=env)
    check(code == 0, "expected success: " + describe(args, code, out, err))
    return out, err


def expect_one_line_error(*args, contains=(), code=None, cwd=None, env=None):
    """A bad input: non-zero exit (not a signal), exactly one line on stderr, no crash."""
    rc, out, err = run(*args, cwd=cwd, env=env)
    info = describe(args, rc, out, err)
    check(rc > 0, "expected a non-zero exit, not a crash or success: " + info)
    if code is not None:
        check(rc == code, f"expected exit {code}: " + info)
    check(err.endswith("\n") and err.count("\n") == 1 and err.strip(),
          "expected exactly one line on stderr: " + info)
    for word in ("terminate called", "Aborted", "Segmentation", "what():"):
        check(word not in err, "crash text on stderr: " + info)
    for text in contains:
        check(text in err, f"expected {text!r} in the message: " + info)
    return err


def png_header(path):
    """(width, height, bit depth, colour type) from the IHDR bytes."""
    with open(path, "rb") as f:
        data = f.read(33)
    check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG signature")
    length, kind = struct.unpack(">I4s", data[8:16])
    check(kind == b"IHDR" and length == 13, f"{path}: first chunk is not IHDR")
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    check(zlib.crc32(data[12:29]) == struct.unpack(">I", data[29:33])[0], f"{path}: bad IHDR CRC")
    return width, height, depth, colour


def png_pixels(path):
    """Decodes an 8-bit RGBA or RGB (rotviz's opaque figures, other tools' files) non-interlaced
    PNG: (width, height, rows of RGBA bytes), an RGB file's alpha 255."""
    with open(path, "rb") as f:
        data = f.read()
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    check(depth == 8 and colour in (2, 6) and interlace == 0, f"{path}: not RGB8/RGBA8")
    bpp = 4 if colour == 6 else 3
    raw, stride, rows, prev = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    if bpp == 3:
        rows = [b"".join(row[i:i + 3] + b"\xff" for i in range(0, stride, 3)) for row in rows]
    return width, height, rows


def pixel(rows, x, y):
    return tuple(rows[y][4 * x:4 * x + 4])


def preset_parameters():
    with open(os.path.join(SOURCE, "assets", "scenes", "rotating-frame.json")) as f:
        return json.load(f)["parameters"]


def read(path):
    with open(path, "rb") as f:
        return f.read()


# --- Listing and help ---------------------------------------------------------------------

@case
def list_presets():
    out, err = expect_ok("list")
    lines = out.splitlines()
    check(any(line.split()[0] == "rotating-frame" for line in lines if line.strip()),
          "rotating-frame is not listed:\n" + out)
    presets = sorted(f[:-5] for f in os.listdir(os.path.join(SOURCE, "assets", "scenes"))
                     if f.endswith(".json"))
    check(len([l for l in lines if l.strip()]) == len(presets),
          f"expected one line per preset {presets}:\n{out}")
    check(err == "", "stderr not empty: " + err)


@case
def describe_lists_every_parameter():
    out, _ = expect_ok("describe", "rotating-frame")
    names = {p["name"]: p["type"] for p in preset_parameters()}
    names.update({"camera.projection": "choice", "camera.azimuth": "angle",
                  "camera.elevation": "angle", "camera.distance": "number",
                  "camera.fov": "angle", "camera.target": "vec3"})
    lines = out.splitlines()
    for name, kind in names.items():
        matching = [l for l in lines if l.split()[:2] == [name, kind]]
        check(matching, f"parameter {name} ({kind}) not described:\n{out}")
        check("default" in matching[0], f"no default for {name}: {matching[0]}")
    for p in preset_parameters():  # each description is printed
        check(p["description"].split(";")[0] in out, f"description of {p['name']} missing")


@case
def preset_name_beside_a_directory_of_that_name():
    # `render rotating-frame --frames : -o rotating-frame` leaves a directory of that name in
    # the working directory; the preset must still load from there.
    with tempfile.TemporaryDirectory() as d:
        os.mkdir(os.path.join(d, "rotating-frame"))
        out, _ = expect_ok("describe", "rotating-frame", cwd=d)
        check(out.startswith("rotating-frame"), "not the preset:\n" + out)


@case
def help_on_every_subcommand():
    for args in ([], ["list"], ["describe"], ["render"], ["diff"]):
        out, _ = expect_ok(*args, "--help")
        check("Usage" in out or "usage" in out, f"no usage text for {args}:\n{out}")
    code, out, err = run()
    check(code != 0 and err.strip(), "no subcommand must be an error")


# --- Bad input: one line on stderr, non-zero exit, nothing written --------------------------

def expect_nothing_written(directory):
    check(os.listdir(directory) == [], f"files left in {directory}: {os.listdir(directory)}")


@case
def unknown_preset_suggests():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.png")
        expect_one_line_error("render", "rotating-frme", "-o", out,
                              contains=("rotating-frme", "rotating-frame"))
        expect_one_line_error("describe", "rotating-frme", contains=("rotating-frame",))
        expect_nothing_written(d)


@case
def malformed_json_names_line_and_column():
    with tempfile.TemporaryDirectory() as d:
        scene = os.path.join(d, "bad.json")
        with open(scene, "w") as f:
            f.write('{\n  "name": "bad",\n  "elements": [\n    {"type": "sphere",, "radius": 1}\n  ]\n}\n')
        out = os.path.join(d, "o.png")
        # The second ',' at line 4, column 23.
        expect_one_line_error("render", scene, "-o", out, contains=(scene, "line 4", "column 23"))
        expect_one_line_error("describe", scene, contains=("line 4", "column 23"))
        check(not os.path.exists(out), "output written for a malformed scene")


@case
def scene_file_with_wrong_types():
    with tempfile.TemporaryDirectory() as d:
        for i, text in enumerate([
                '{"name": "s", "timeline": {"loop": "yes"}}',
                '{"name": "s", "elements": [{"type": "sphere", "radius": true}]}',
                '{"name": "s", "elements": [{"type": "sphere", "color": "purple"}]}',
                '{"name": "s", "nmae": 1}',
        ]):
            scene = os.path.join(d, f"s{i}.json")
            with open(scene, "w") as f:
                f.write(text)
            expect_one_line_error("render", scene, "-o", os.path.join(d, "o.png"), "--size", "32x32")
        expect_one_line_error("render", os.path.join(d, "absent.json"), contains=("absent.json",))
        check(not os.path.exists(os.path.join(d, "o.png")), "output written for a bad scene")


@case
def unknown_parameter_suggests():
    with tempfile.TemporaryDirectory() as d:
        expect_one_line_error("render", "rotating-frame", "-o", os.path.join(d, "o.png"),
                              "--set", "axsi=1,0,0", contains=("axsi", "axis"))
        expect_one_line_error("render", "rotating-frame", "-o", os.path.join(d, "o.png"),
                              "--set", "axis", contains=("name=value",))
        expect_nothing_written(d)


@case
def wrong_type_values():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.png")
        for assignment, word in [("frames=abc", "frames"), ("frames=0", "frames"),
                                 ("trails=maybe", "trails"), ("axis=1,2", "axis"),
                                 ("angle=100", "angle"), ("axis=0,0,0", "axis")]:
            expect_one_line_error("render", "rotating-frame", "-o", out, "--size", "32x32",
                                  "--set", assignment, contains=(word,))
        expect_nothing_written(d)


@case
def bad_sizes():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.png")
        # A representative few: frame_range_test.cpp covers the parsing itself.
        for size in ["0x100", "100x0", "100000x100", "9000x9000", "abc", "-5x10"]:
            expect_one_line_error("render", "rotating-frame", "-o", out, "--size=" + size,
                                  contains=("--size",))
        expect_nothing_written(d)


@case
def unwritable_output():
    # CI runs as root, so permissions cannot make a path unwritable: use a path under a
    # regular file (ENOTDIR), and /proc.
    with tempfile.TemporaryDirectory() as d:
        plain = os.path.join(d, "plain")
        with open(plain, "w") as f:
            f.write("a file")
        for out in [os.path.join(plain, "o.png"), os.path.join(plain, "sub", "o.png"),
                    "/proc/rotviz-cli-test.png"]:
            expect_one_line_error("render", "rotating-frame", "-o", out, "--size", "32x32", "-q")
            check(not os.path.exists(out), f"{out} exists")
        expect_one_line_error("render", "rotating-frame", "-o", os.path.join(plain, "seq"),
                              "--frames", "0:2", "--size", "32x32", "-q")
        check(read(plain) == b"a file", "the regular file was changed")
        check(os.listdir(d) == ["plain"], f"stray files: {os.listdir(d)}")


@case
def bad_frame_ranges():
    with tempfile.TemporaryDirectory() as d:
        seq = os.path.join(d, "seq")
        base = ["render", "rotating-frame", "--set", "frames=10", "--size", "32x32", "-o"]
        for frames in ["3-6", "6:3", "0:11", "-1:3"]:
            expect_one_line_error(*base, seq, "--frames=" + frames)
        for frame in ["10", "-1", "x"]:
            expect_one_line_error(*base, os.path.join(d, "o.png"), f"--frame={frame}")
        expect_one_line_error(*base, os.path.join(d, "o.png"), "--frame", "1", "--frames", "1:2")
        expect_one_line_error(*base, os.path.join(d, "o.jpg"), "--frame", "1")
        # An empty range or list is an error, not a still figure.
        for option in ["--frames", "--strip", "--sheet"]:
            expect_one_line_error(*base, os.path.join(d, "o.png"), option, "",
                                  contains=(option, "empty"))
        expect_nothing_written(d)


@case
def diff_errors():
    with tempfile.TemporaryDirectory() as d:
        text = os.path.join(d, "text.png")
        with open(text, "w") as f:
            f.write("not a png")
        missing = os.path.join(d, "missing.png")
        expect_one_line_error("diff", missing, text, code=2, contains=("missing.png",))
        expect_one_line_error("diff", text, text, code=2, contains=("text.png",))
        expect_one_line_error("diff", text, code=2)


# --- Rendering ----------------------------------------------------------------------------

@case
def render_one_frame():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "frame.png")
        _, err = expect_ok("render", "rotating-frame", "--frame", "5", "--size", "96x64", "-q",
                           "-o", out)
        check(err == "", "stderr with -q: " + err)
        check(png_header(out) == (96, 64, 8, 2), f"IHDR {png_header(out)}, expected 96x64 RGB8 (opaque)")
        check(os.listdir(d) == ["frame.png"], f"stray files: {os.listdir(d)}")
        w, h, rows = png_pixels(out)
        check(pixel(rows, 0, 0) == (255, 255, 255, 255), f"corner {pixel(rows, 0, 0)} is not white")
        drawn = sum(1 for y in range(h) for x in range(w) if pixel(rows, x, y)[:3] != (255, 255, 255))
        check(drawn > w * h // 50, f"only {drawn} drawn pixels")


@case
def render_transparent():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "t.png")
        expect_ok("render", "rotating-frame", "--size", "80x60", "--transparent", "-q", "-o", out)
        w, h, rows = png_pixels(out)
        check(pixel(rows, 0, 0)[3] == 0, f"corner {pixel(rows, 0, 0)} is not transparent")
        opaque = sum(1 for y in range(h) for x in range(w) if pixel(rows, x, y)[3] == 255)
        check(opaque > 0, "nothing opaque drawn")


@case
def render_frame_range():
    with tempfile.TemporaryDirectory() as d:
        seq = os.path.join(d, "seq")
        expect_ok("render", "rotating-frame", "--frames", "3:6", "--size", "48x32", "-q", "-o", seq)
        names = sorted(os.listdir(seq))
        check(names == ["frame_00003.png", "frame_00004.png", "frame_00005.png"],
              f"unexpected files {names}")
        for name in names:
            check(png_header(os.path.join(seq, name)) == (48, 32, 8, 2), f"{name}: bad header")
        check(read(os.path.join(seq, names[0])) != read(os.path.join(seq, names[2])),
              "frames 3 and 5 are identical: the frame is not animated")
        # Frame 4 of the range is the same image as --frame 4 alone.
        single = os.path.join(d, "f4.png")
        expect_ok("render", "rotating-frame", "--frame", "4", "--size", "48x32", "-q", "-o", single)
        code, out, err = run("diff", single, os.path.join(seq, "frame_00004.png"))
        check(code == 0, "range frame differs from single frame: " + out + err)


@case
def failed_render_keeps_existing_file():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "keep.png")
        expect_ok("render", "rotating-frame", "--frame", "2", "--size", "40x30", "-q", "-o", out)
        before = read(out)
        for bad in (["--set", "frames=zero"], ["--frame", "100000"], ["--set", "axis=0,0,0"]):
            expect_one_line_error("render", "rotating-frame", "--size", "40x30", "-q", "-o", out, *bad)
            check(read(out) == before, f"{out} changed by a failed render {bad}")
        check(os.listdir(d) == ["keep.png"], f"stray files: {os.listdir(d)}")
        # A target that cannot be replaced (a directory named like a PNG): error, no temp file.
        os.mkdir(os.path.join(d, "dir.png"))
        expect_one_line_error("render", "rotating-frame", "--size", "40x30", "-q", "-o",
                              os.path.join(d, "dir.png"))
        check(sorted(os.listdir(d)) == ["dir.png", "keep.png"], f"stray files: {os.listdir(d)}")


# --- hostile input (docs/hardening.md) ---------------------------------------------------

def files_under(directory):
    return sorted(os.path.relpath(os.path.join(root, f), directory)
                  for root, _, names in os.walk(directory) for f in names)


@case
def scene_name_cannot_steer_output():
    with tempfile.TemporaryDirectory() as d:
        work = os.path.join(d, "a", "b")
        os.makedirs(work)
        for name in ("../../escape", "/tmp/escape", ".hidden", "x/y"):
            with open(os.path.join(work, "s.json"), "w") as f:
                json.dump({"name": name, "elements": [{"type": "sphere"}]}, f)
            expect_one_line_error("render", "s.json", "--size", "40x30", "-q", code=2, cwd=work,
                                  contains=("s.json.name", "is not allowed"))
            check(files_under(d) == ["a/b/s.json"], f"{name}: files written: {files_under(d)}")
        # A plain name goes to renders/NAME.png under the working directory, and -o anywhere.
        with open(os.path.join(work, "s.json"), "w") as f:
            json.dump({"name": "plain", "elements": [{"type": "sphere"}]}, f)
        expect_ok("render", "s.json", "--size", "40x30", "-q", cwd=work)
        expect_ok("render", "s.json", "--size", "40x30", "-q", "-o", os.path.join(d, "o.png"),
                  cwd=work)
        check(files_under(d) == ["a/b/renders/plain.png", "a/b/s.json", "o.png"],
              f"files written: {files_under(d)}")


@case
def hostile_scene_files():
    with tempfile.TemporaryDirectory() as d:
        def scene(name, text):
            path = os.path.join(d, name)
            with open(path, "w") as f:
                f.write(text)
            return path

        huge = scene("huge.json", '{"name": "h", "elements": [' +
                     ",".join(['{"type": "frame"}'] * 2_000_000) + "]}")
        # The size limit's message: refused from a stat(), not after a parse.
        expect_one_line_error("render", huge, "-q", code=2, contains=("the limit is 4194304",))
        deep = scene("deep.json", '{"name": "d", "elements": [{"type": "frame", "rotation": ' +
                     '{"compose": [' * 100_000 + '"identity"' + "]}" * 100_000 + "}]}")
        expect_one_line_error("render", deep, "-q", code=2, contains=("nested more than 64",))
        many = scene("many.json", json.dumps({"name": "m", "elements": [
            {"type": "trail", "point": [1, 0, 0], "to": 1, "samples": 20000,
             "rotation": {"rotvec": [0, 0, "t"]}}] * 200}))
        expect_one_line_error("render", many, "-q", code=2,
                              contains=("expression nodes",))
        fifo = os.path.join(d, "fifo.json")
        os.mkfifo(fifo)  # would block a reader forever
        expect_one_line_error("render", fifo, "-q", code=2, contains=("not a regular file",))
        os.symlink("/dev/zero", os.path.join(d, "zero.json"))
        expect_one_line_error("render", os.path.join(d, "zero.json"), "-q", code=2,
                              contains=("not a regular file",))
        check(files_under(d) == ["deep.json", "fifo.json", "huge.json", "many.json", "zero.json"],
              f"files written: {files_under(d)}")


@case
def hostile_png_files():
    with tempfile.TemporaryDirectory() as d:
        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

        def header(width, height):
            return (b"\x89PNG\r\n\x1a\n" +
                    chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
                    chunk(b"IDAT", zlib.compress(b"\0" * 64)))

        good = os.path.join(d, "good.png")
        expect_ok("render", "rotating-frame", "--size", "40x30", "-q", "-o", good)
        for name, data, message in (
                ("area.png", header(9000, 9000), "beyond the limit of 67108864 pixels"),
                ("side.png", header(20000, 1), "limit"),
                ("cut.png", header(40, 30)[:40], "cannot decode"),
                ("empty.png", b"", "is not a PNG file")):
            path = os.path.join(d, name)
            with open(path, "wb") as f:
                f.write(data)
            expect_one_line_error("diff", path, good, code=2, contains=(path, message))


# --- diff ---------------------------------------------------------------------------------

@case
def diff_exit_codes():
    with tempfile.TemporaryDirectory() as d:
        a, b, small = (os.path.join(d, n) for n in ("a.png", "b.png", "small.png"))
        expect_ok("render", "rotating-frame", "--frame", "0", "--size", "64x48", "-q", "-o", a)
        expect_ok("render", "rotating-frame", "--frame", "30", "--size", "64x48", "-q", "-o", b)
        expect_ok("render", "rotating-frame", "--frame", "0", "--size", "32x24", "-q", "-o", small)
        code, out, err = run("diff", a, a)
        check(code == 0, "same file: " + out + err)
        check("pass" in out, "no result line: " + out)
        code, out, err = run("diff", a, b)
        check(code == 1, "different frames must differ: exit %d\n%s%s" % (code, out, err))
        for word in ("largest", "beyond", "rms"):
            check(word in out, f"no {word} in the metrics:\n{out}")
        code, out, err = run("diff", a, small)
        check(code == 1, "size mismatch must be exit 1: " + out + err)
        check("64x48" in out + err and "32x24" in out + err, "sizes not reported: " + out + err)
        # Loose enough tolerances accept the difference.
        code, out, err = run("diff", a, b, "--max-channel", "255")
        check(code == 0, "max-channel 255 must pass: " + out + err)
        code, out, err = run("diff", a, b, "--max-fraction", "1")
        check(code == 0, "max-fraction 1 must pass: " + out + err)
        expect_one_line_error("diff", a, b, "--max-channel", "300")
        # The diff strip: actual | expected | difference, three widths.
        strip = os.path.join(d, "strip.png")
        code, out, err = run("diff", a, b, "--diff-out", strip)
        check(code == 1, "diff-out run: " + out + err)
        check(png_header(strip) == (3 * 64, 48, 8, 2), f"diff strip header {png_header(strip)}")
        check(strip in out, "diff image path not printed:\n" + out)
        _, _, rows = png_pixels(strip)
        _, _, rows_a = png_pixels(a)
        # Left third is actual over grey: the white background stays white.
        check(pixel(rows, 0, 0) == (255, 255, 255, 255), f"strip corner {pixel(rows, 0, 0)}")
        check(pixel(rows_a, 0, 0)[:3] == (255, 255, 255), "actual corner not white")
        # --diff-out is written whatever the verdict (issue 29): identical and within tolerance
        # too; images of two sizes have none, and the line says so.
        for name, args, code_wanted in (("same.png", (a, a), 0), ("loose.png", (a, b, "--max-channel", "255"), 0)):
            out_png = os.path.join(d, name)
            code, out, err = run("diff", *args, "--diff-out", out_png)
            check(code == code_wanted and os.path.exists(out_png) and f"diff image: {out_png} (" in out,
                  f"diff-out {name}: exit {code}\n{out}{err}")
            check(png_header(out_png)[:2] == (3 * 64, 48), f"diff strip {name} header {png_header(out_png)}")
        nosize = os.path.join(d, "nosize.png")
        code, out, err = run("diff", a, small, "--diff-out", nosize)
        check(code == 1 and not os.path.exists(nosize)
              and f"diff image: {nosize} not written (images of different sizes have no difference)" in out,
              f"diff-out of two sizes: exit {code}\n{out}{err}")


def expect_printable_error(args, contains=()):
    """Issue 18: a bad input quoting non-ASCII or invalid bytes: exit 2, one line on stderr that
    is strict UTF-8 with no control character, naming the place."""
    p = subprocess.run([ROTVIZ, *args], capture_output=True, timeout=120)
    info = f"rotviz {args!r} -> exit {p.returncode}\nstderr: {p.stderr!r}"
    check(p.returncode == 2, "expected exit 2: " + info)
    try:
        err = p.stderr.decode("utf-8", errors="strict")
    except UnicodeDecodeError as e:
        raise Failure(f"stderr is not valid UTF-8 ({e}): " + info)
    check(err.endswith("\n") and err.count("\n") == 1, "expected exactly one line: " + info)
    check(all(c >= " " and c != "\x7f" for c in err[:-1]), "control character on stderr: " + info)
    for text in contains:
        check(text in err, f"expected {text!r} in the message: " + info)
    return err


@case
def non_utf8_in_scene_files_and_set_values():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "o.png")
        def scene(name, data):
            path = os.path.join(d, name)
            with open(path, "wb") as f:
                f.write(data)
            return path
        frame = b'{"type": "frame"}'
        cases = [
            # Invalid bytes inside a string and outside one: nlohmann's message quotes them.
            (b'{"name": "s\xff\xfe", "elements": []}', ("bad1.json", "line 1")),
            (b'{"name": "s",\n "elements": [\xc3\xa9]}', ("bad2.json", "line 2")),
            (b'{"name": "s", "elements": [' + frame + b']}\xed\xa0\x80', ("bad3.json", "line 1")),
            (b'{"name": "s", "elements": ["\xe2\x82"]}', ("bad4.json", "line 1")),
            # Valid non-ASCII in the wrong place: unknown keys, names, a text template.
            ('{"name": "s", "élements": []}'.encode(), ("bad5.json", "élements")),
            (('{"name": "' + "é" * 70 + '", "elements": []}').encode(),
             ("bad6.json", ".name", "é" * 64 + "…")),
            ('{"name": "s", "caption": "θ = {θ😀:.2x}", "elements": []}'.encode(),
             ("bad7.json", "caption", "{θ😀:.2x}")),
            ('{"name": "s", "elements": [{"type": "främe\U0001F600"}]}'.encode(),
             ("bad8.json", "elements[0]", "främe\U0001F600")),
            (b'{"name": "s", "elements": [{"type": "sphere", "color": "#\xf0\x9f\x98\x80"}]}',
             ("bad9.json", "elements[0].color")),
            (b'{"name": "s", "elements": [{"type": "frame", "rotation": {"rotvec": ["t\xc2\xa0+1", 0, 0]}}]}',
             ("bad10.json", "elements[0].rotation")),
        ]
        for i, (data, words) in enumerate(cases, start=1):
            path = scene(f"bad{i}.json", data)
            expect_printable_error(["render", path, "-o", out, "--size", "32x32"], contains=words)
        # A scene file whose very name is not UTF-8.
        bad_name = os.path.join(os.fsencode(d), b"n\xff.json")
        with open(bad_name, "wb") as f:
            f.write(b'{"name": "s", "nmae": 1}')
        expect_printable_error([b"render", bad_name, b"-o", out.encode()], contains=("n\\xff.json",))
        # --set values and names with such characters.
        for assignment, words in [
                (b"angle=\xff", ("angle",)), ("angle=π/2é".encode(), ("angle", "π/2é")),
                (b"axis=1,\xed\xa0\x80,0", ("axis",)), ("ängle=1".encode(), ("ängle",)),
                (b"angle=1\x1b[31m", ("angle", "\\x1b")), (b"an\xc3gle=1", ("an\\xc3gle",)),
                (b"trails=\xf0\x9f\x98", ("trails",)), ("sequence=ZYZ😀".encode(), ("sequence",))]:
            preset = "euler-gimbal" if assignment.startswith(b"sequence") else "rotating-frame"
            expect_printable_error([b"render", preset.encode(), b"-o", out.encode(), b"--size",
                                    b"32x32", b"--set", assignment], contains=words)
        check(not os.path.exists(out), "output written for a bad scene or --set value")


def stand_ins(d, soname, variable):
    """The environments of a library that does not load (an empty file named `soname`, in a
    directory of its own under `d`) and of the stand-in in the directory that the environment
    variable `variable` names (tests/cli/CMakeLists.txt: rotviz_stand_in_test)."""
    broken = os.path.join(d, "broken")
    os.makedirs(broken, exist_ok=True)
    open(os.path.join(broken, soname), "w").close()  # not an ELF file
    return {"LD_LIBRARY_PATH": broken}, {"LD_LIBRARY_PATH": os.environ[variable]}


def expect_convert_works(env, without):
    """`convert` needs no renderer, PDF or window library: it works in `env` all the same."""
    p = subprocess.run([ROTVIZ, "convert", "--to", "quat"], input='{"quat":[1,0,0,0]}\n',
                       capture_output=True, text=True, timeout=60, env={**os.environ, **env})
    check(p.returncode == 0 and p.stdout == '{"quat":[1,0,0,0]}\n',
          f"convert without {without}: exit {p.returncode}\n{p.stdout}{p.stderr}")


@case
def gl_library_errors():
    """libOSMesa is opened by the first GL context only (src/render/context.cpp): a library that
    cannot be loaded, or one that lacks GL functions, is one line when rendering, and the
    commands that never render do not touch it. ROTVIZ_OSMESA_STUB is the directory of
    tests/cli/osmesa_stub.cpp's libOSMesa.so.8, which lacks glBlitFramebuffer and
    glDrawElementsBaseVertex."""
    with tempfile.TemporaryDirectory() as d:
        env, stand_in = stand_ins(d, "libOSMesa.so.8", "ROTVIZ_OSMESA_STUB")
        out = os.path.join(d, "x.png")
        expect_one_line_error("render", "rotating-frame", "--size", "32x32", "-o", out, code=2,
                              env=env, contains=("render error: cannot load the OpenGL library",
                                                 "libOSMesa.so.8", "libosmesa6"))
        check(not os.path.exists(out), "output written without a renderer")
        version, _ = expect_ok("--version", env=env)
        check("renderer: unavailable: cannot load the OpenGL library" in version,
              f"--version without the library printed:\n{version}")
        listed, _ = expect_ok("list", env=env)
        check("rotating-frame" in listed, f"rotviz list without the library printed:\n{listed}")
        expect_convert_works(env, "the library")
        expect_one_line_error("render", "rotating-frame", "--size", "32x32", "-o", out, code=2,
                              env=stand_in,
                              contains=("render error: libOSMesa.so.8 lacks glBlitFramebuffer, "
                                        "glDrawElementsBaseVertex",))
        check(not os.path.exists(out), "output written without a renderer")


@case
def pdf_library_errors():
    """libcairo is opened by the first PDF only (src/output/cairo_library.cpp): a library that
    cannot be loaded, or one that lacks functions, is one line when writing a PDF, and PNG
    renders and convert do not touch it. ROTVIZ_CAIRO_STUB is the directory of
    tests/cli/cairo_stub.cpp's libcairo.so.2, which lacks cairo_pdf_surface_set_metadata and
    cairo_show_text."""
    with tempfile.TemporaryDirectory() as d:
        broken, stand_in = stand_ins(d, "libcairo.so.2", "ROTVIZ_CAIRO_STUB")
        pdf = os.path.join(d, "x.pdf")
        for env, contains in (
                (broken, ("cannot load the PDF library", "libcairo.so.2", "libcairo2")),
                (stand_in,
                 ("libcairo.so.2 lacks cairo_pdf_surface_set_metadata, cairo_show_text",
                  "libcairo2"))):
            expect_one_line_error("render", "rotating-frame", "--size", "32x32", "-o", pdf, code=2,
                                  env=env, contains=contains)
            check(not os.path.exists(pdf), "a PDF written without cairo")
            png = os.path.join(d, "x.png")
            expect_ok("render", "rotating-frame", "--size", "32x32", "-q", "-o", png, env=env)
            check(png_header(png)[:2] == (32, 32), "no 32x32 PNG without cairo")
            os.remove(png)
            expect_convert_works(env, "cairo")


@case
def window_library_errors():
    """libSDL2 is opened by the viewer's window only (src/app/viewer/sdl_library.cpp): a library
    that cannot be loaded, or one that lacks functions, is one line when the window opens (before
    it needs a display), and the headless viewer does not touch it. ROTVIZ_SDL_STUB is the
    directory of tests/cli/sdl_stub.cpp's libSDL2-2.0.so.0, which lacks SDL_CreateWindow and
    SDL_PollEvent. Without a display, the window is one line too."""
    with tempfile.TemporaryDirectory() as d:
        broken, stand_in = stand_ins(d, "libSDL2-2.0.so.0", "ROTVIZ_SDL_STUB")
        steps = os.path.join(d, "steps.json")
        with open(steps, "w") as f:
            f.write('[{"frames": 1}]')
        for env, contains in (
                (broken, ("cannot load the window library", "libSDL2-2.0.so.0", "libsdl2-2.0-0",
                          "--headless")),
                (stand_in,
                 ("libSDL2-2.0.so.0 lacks SDL_CreateWindow, SDL_PollEvent", "libsdl2-2.0-0"))):
            expect_one_line_error("view", "rotating-frame", "--size", "480x270", "--script", steps,
                                  code=2, env=env, contains=contains)
            shot = os.path.join(d, "shot.png")
            expect_ok("view", "rotating-frame", "--headless", "--size", "480x270", "--screenshot",
                      shot, env=env)
            check(png_header(shot)[1] == 270, "no headless screenshot without SDL")
            os.remove(shot)
        # The library itself, without a display: one line at once (SDL would otherwise fall back
        # to its offscreen driver, and the viewer wait for events that never come).
        expect_one_line_error("view", "rotating-frame", "--size", "480x270", "--script", steps,
                              code=2, env={"DISPLAY": "", "WAYLAND_DISPLAY": ""},
                              contains=("no display", "--headless"))


def main(cases=CASES, doc=__doc__):
    """Runs the case named on the command line (animation_test.py shares this)."""
    global ROTVIZ, SOURCE
    if len(sys.argv) == 2 and sys.argv[1] == "--list":
        print("\n".join(cases))
        return 0
    if len(sys.argv) != 4 or sys.argv[3] not in cases:
        print(doc + "\ncases: " + " ".join(cases), file=sys.stderr)
        return 2
    ROTVIZ, SOURCE = os.path.abspath(sys.argv[1]), sys.argv[2]
    try:
        cases[sys.argv[3]]()
    except Failure as e:
        print(f"FAIL {sys.argv[3]}: {e}", file=sys.stderr)
        return 1
    print(f"ok {sys.argv[3]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
