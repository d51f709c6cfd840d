#!/usr/bin/python3
"""CLI tests of `rotviz convert --from-file` (issue 25, docs/recorded-orientations.md): for each
log format a file written here from known rotations (repr() floats: full precision) printed back
to 1e-12, and resampled (--at, --rate) equal to slerp of the known samples computed here; sign
flips, gaps, a repeated time (warning; --strict an error), unsorted and corrupt files, each with
its one-line message; usage errors; the real TUM log in ../shared/data (skipped, exit 77, when
absent).

Usage: log_cli_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner)
Only the standard library (numpy, when installed, also writes one .npy file).
"""
import json
import math
import os
import random
import struct
import sys
import tempfile

import cli_test
from cli_test import check, expect_ok, expect_one_line_error, run

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Skip(Exception):
    pass


def known_rotations(n, seed=5):
    """n random unit quaternions [w, x, y, z]."""
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        q = [rng.gauss(0, 1) for _ in range(4)]
        s = math.sqrt(sum(c * c for c in q))
        out.append([c / s for c in q])
    return out


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def slerp(a, b, u):
    """The shorter-arc slerp, written out (Shoemake): the angle between a and b on S^3 is
    2 atan2(|a - b|, |a + b|)."""
    if dot(a, b) < 0:
        b = [-c for c in b]
    diff = math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
    summ = math.sqrt(sum((x + y) ** 2 for x, y in zip(a, b)))
    om = 2 * math.atan2(diff, summ)
    if om < 1e-10:
        q = [(1 - u) * x + u * y for x, y in zip(a, b)]
    else:
        s = math.sin(om)
        q = [math.sin((1 - u) * om) / s * x + math.sin(u * om) / s * y for x, y in zip(a, b)]
    n = math.sqrt(dot(q, q))
    return [c / n for c in q]


def same_rotation(got, want, tol, what):
    s = -1.0 if dot(got, want) < 0 else 1.0
    err = max(abs(g - s * w) for g, w in zip(got, want))
    check(err <= tol, f"{what}: got {got}, expected {want} (up to sign), error {err}")


def matrix_of(q):
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def rotvec_of(q):
    w, x, y, z = q if q[0] >= 0 else [-c for c in q]
    v = math.sqrt(x * x + y * y + z * z)
    angle = 2 * math.atan2(v, w)
    return [c / v * angle for c in (x, y, z)]


def npy_bytes(rows, fortran=False, descr="<f8"):
    """A .npy file (version 1.0) as numpy.save writes it, of a 2-D list of rows."""
    n, k = len(rows), len(rows[0])
    header = "{'descr': '%s', 'fortran_order': %s, 'shape': (%d, %d), }" % (
        descr, "True" if fortran else "False", n, k)
    header += " " * ((64 - (10 + len(header) + 1) % 64) % 64) + "\n"
    values = [rows[i][j] for j in range(k) for i in range(n)] if fortran else \
        [v for row in rows for v in row]
    fmt = "<%d%s" % (len(values), "d" if descr == "<f8" else "f")
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + \
        struct.pack(fmt, *values)


def write(d, name, data):
    path = os.path.join(d, name)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
    return path


def lines_of(out):
    return [json.loads(line) for line in out.splitlines()]


def known_files(d, known, times):
    """Every format, written from `known` at `times`: [(label, convert arguments)]."""
    r = repr
    tum = "# timestamp tx ty tz qx qy qz qw\n" + "".join(
        f"{r(1305031098 + t)} 1 2 3 {r(q[1])} {r(q[2])} {r(q[3])} {r(q[0])}\n"
        for t, q in zip(times, known))
    euroc = "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y " \
            "[],q_RS_z [],v_RS_R_x [m s^-1]\n" + "".join(
                f"{1403636579758555392 + round(t * 1e9)},0,0,0,{r(q[0])},{r(q[1])},{r(q[2])},"
                f"{r(q[3])},7\n" for t, q in zip(times, known))
    kitti = "".join(" ".join(f"{r(m[i][0])} {r(m[i][1])} {r(m[i][2])} 0" for i in range(3)) + "\n"
                    for m in map(matrix_of, known))
    ktimes = "".join(f"{r(t)}\n" for t in times)
    csv = "stamp,x,y,z,w\n" + "".join(f"{r(t)},{r(q[1])},{r(q[2])},{r(q[3])},{r(q[0])}\n"
                                      for t, q in zip(times, known))
    jsonl = "".join(json.dumps({"t": t + 40, "quat": q}) + "\n" if i % 3 == 0 else
                    json.dumps({"t": t + 40, "matrix": matrix_of(q)}) + "\n" if i % 3 == 1 else
                    json.dumps({"t": t + 40, "rotvec": rotvec_of(q)}) + "\n"
                    for i, (t, q) in enumerate(zip(times, known)))
    rows = [[t, q[1], q[2], q[3], q[0]] for t, q in zip(times, known)]
    npy_spec = json.dumps({"time": 0, "quat": [4, 1, 2, 3]})
    files = [
        ("tum", ["--from-file", write(d, "log.txt", tum), "--format", "tum"]),
        ("euroc", ["--from-file", write(d, "data.csv", euroc), "--format", "euroc"]),
        ("kitti", ["--from-file", write(d, "poses.txt", kitti), "--format", "kitti", "--times",
                   write(d, "times.txt", ktimes)]),
        ("csv", ["--from-file", write(d, "log.csv", csv), "--format", "csv", "--columns",
                 json.dumps({"time": "stamp", "quat": ["w", "x", "y", "z"]})]),
        ("jsonl", ["--from-file", write(d, "log.jsonl", jsonl), "--format", "jsonl"]),
        ("npy", ["--from-file", write(d, "c.npy", npy_bytes(rows)), "--format", "npy",
                 "--columns", npy_spec]),
        ("npy-fortran", ["--from-file", write(d, "f.npy", npy_bytes(rows, fortran=True)),
                         "--format", "npy", "--columns", npy_spec]),
        ("auto-tum", ["--from-file", os.path.join(d, "log.txt")]),
        ("auto-euroc", ["--from-file", os.path.join(d, "data.csv"), "--format", "auto"]),
    ]
    try:
        import numpy
        path = os.path.join(d, "numpy.npy")
        numpy.save(path, numpy.asfortranarray(numpy.array(rows)))
        files.append(("numpy.save", ["--from-file", path, "--columns", npy_spec]))
    except ImportError:
        pass
    return files


@case
def every_format_prints_the_known_rotations():
    known = known_rotations(25)
    times = [0.25 * i for i in range(25)]
    with tempfile.TemporaryDirectory() as d:
        for label, args in known_files(d, known, times):
            out, err = expect_ok("convert", *args, "--to", "quat")
            check(err == "", f"{label}: stderr {err!r}")
            got = lines_of(out)
            check(len(got) == len(known), f"{label}: {len(got)} lines for {len(known)} samples")
            for i, (line, q) in enumerate(zip(got, known)):
                check(list(line) == ["t", "quat"], f"{label}: keys {list(line)}")
                check(abs(line["t"] - times[i]) <= 1e-12, f"{label}: t {line['t']} != {times[i]}")
                check(line["quat"][0] >= 0, f"{label}: quat not canonical {line['quat']}")
                same_rotation(line["quat"], q, 1e-12, f"{label} sample {i}")


@case
def resampled_times_equal_slerp_of_the_samples():
    known = known_rotations(25, seed=9)
    times = [0.25 * i for i in range(25)]
    with tempfile.TemporaryDirectory() as d:
        for label, args in known_files(d, known, times):
            out, _ = expect_ok("convert", *args, "--to", "quat", "--at", "0.05:6:0.1")
            got = lines_of(out)
            check(len(got) == 60, f"{label}: {len(got)} lines for --at 0.05:6:0.1")
            for k, line in enumerate(got):
                t = 0.05 + k * 0.1
                check(abs(line["t"] - t) <= 1e-12, f"{label}: t {line['t']} != {t}")
                i = min(int(t / 0.25), 23)
                want = slerp(known[i], known[i + 1], (t - times[i]) / 0.25)
                same_rotation(line["quat"], want, 1e-12, f"{label} at t = {t}")


@case
def same_keys_and_numbers_as_convert():
    """--to matrix,quat,rotvec,axis-angle,euler:ZYX: the keys of convert's own lines after "t"."""
    known = known_rotations(6, seed=3)
    kinds = "matrix,quat,rotvec,axis-angle,euler:ZYX"
    with tempfile.TemporaryDirectory() as d:
        args = known_files(d, known, [0.25 * i for i in range(6)])[0][1]
        out, _ = expect_ok("convert", *args, "--to", kinds, "--degrees")
        for line, q in zip(lines_of(out), known):
            code, ref, err = run("convert", "--from", "quat", "--to", kinds, "--degrees", "--json",
                                 *map(repr, q))
            ref = json.loads(ref)
            check(list(line) == ["t"] + list(ref), f"keys {list(line)} vs convert's {list(ref)}")
            check(abs(line["euler"]["ZYX"]["angles"][1] - ref["euler"]["ZYX"]["angles"][1]) < 1e-9,
                  f"{line} vs {ref}")
            for a, b in zip(sum(line["matrix"], []), sum(ref["matrix"], [])):
                check(abs(a - b) < 1e-12, f"matrix {line['matrix']} vs {ref['matrix']}")


@case
def sign_flips_do_not_turn_the_long_way():
    # Small turns about z written with alternating signs: q, -q, q, ...
    with tempfile.TemporaryDirectory() as d:
        text = ""
        for i in range(6):
            a = 0.1 * i
            s = -1 if i % 2 else 1
            text += f"{i} 0 0 0 0 0 {repr(s * math.sin(a / 2))} {repr(s * math.cos(a / 2))}\n"
        path = write(d, "flip.txt", text)
        out, _ = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "rotvec",
                           "--at", "0:5:0.25")
        for line in lines_of(out):
            want = 0.1 * line["t"]  # the short way: the angle grows linearly
            check(abs(line["rotvec"][2] - want) < 1e-12 and abs(line["rotvec"][0]) < 1e-15,
                  f"t = {line['t']}: rotvec {line['rotvec']}, expected [0, 0, {want}]")


@case
def gaps_are_slerped_across_and_rate_covers_the_log():
    known = known_rotations(3, seed=4)
    times = [0.0, 1.0, 5.0]  # a 4 s gap
    with tempfile.TemporaryDirectory() as d:
        text = "".join(f"{t} 0 0 0 {q[1]!r} {q[2]!r} {q[3]!r} {q[0]!r}\n" for t, q in zip(times, known))
        path = write(d, "gap.txt", text)
        out, err = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "quat",
                             "--rate", "2")
        got = lines_of(out)
        check([line["t"] for line in got] == [k / 2 for k in range(11)], out)
        for line in got:
            t = line["t"]
            i = 0 if t < 1 else 1
            want = slerp(known[i], known[i + 1], (t - times[i]) / (times[i + 1] - times[i]))
            same_rotation(line["quat"], want, 1e-12, f"t = {t}")
        # B is included when it falls on a step, not otherwise.
        out, _ = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "quat",
                           "--at", "0:1:0.1")
        check([line["t"] for line in lines_of(out)][-1] == 1 and len(out.splitlines()) == 11, out)
        out, _ = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "quat",
                           "--at", "0:0.95:0.1")
        check(len(out.splitlines()) == 10, out)
        # Beyond the log: clamped, with one warning.
        out, err = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "quat",
                             "--at", "4:6:1")
        check(err.count("\n") == 1 and "reaches beyond the log's samples (0 to 5 s)" in err, err)
        same_rotation(lines_of(out)[2]["quat"], known[2], 1e-15, "t = 6 after the end")


@case
def repeated_time_warns_and_strict_refuses():
    with tempfile.TemporaryDirectory() as d:
        path = write(d, "rep.txt", "0 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 1 0\n0.5 0 0 0 1 0 0 0\n"
                                   "1 0 0 0 0 0 0 1\n")
        out, err = expect_ok("convert", "--from-file", path, "--format", "tum", "--to", "quat")
        check(err == f"rotviz convert: {path}, line 3: warning: the time of line 3 repeats line 2's "
              "(0.5 s after the first sample): the first of the two is kept\n", err)
        got = lines_of(out)
        check([line["t"] for line in got] == [0, 0.5, 1], out)
        same_rotation(got[1]["quat"], [0, 0, 0, 1], 0, "the first of the two")
        expect_one_line_error("convert", "--from-file", path, "--format", "tum", "--to",
                              "quat", "--strict", code=1,
                                    contains=[f"{path}, line 3: the time of line 3 repeats line 2's",
                                              "strict: a repeated time is an error"])


BAD = [
    # (name, format, text, message after the path)
    ("unsorted", "tum", "0 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n",
     ", line 3: time goes backwards: 1 s after the first sample, before line 2's 2 s"),
    ("missing", "tum", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n",
     ", line 2: expected 8 values (timestamp tx ty tz qx qy qz qw), got 7"),
    ("unparsable", "tum", "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 one\n", ", line 2: qw \"one\" is not a number"),
    ("nan", "tum", "0 0 0 0 nan 0 0 1\n", ", line 1: qx is NaN; every value must be finite"),
    ("inf", "tum", "0 0 0 0 0 0 0 inf\n", ", line 1: qw \"inf\" is infinite"),
    ("norm", "tum", "0 0 0 0 0 0 0 0.9\n", ", line 1: the quaternion [w, x, y, z] = [0.9, 0, 0, 0] "
     "has norm 0.9; a rotation needs | |q| - 1 | <= 0.01"),
    ("matrix", "kitti", "1 0 0 0 0 1 0 0 0 0 -1 0\n",
     ", line 1: the matrix is not a rotation: ||R^T R - I||_F = 0, det = -1"),
    ("header", "csv", "t,qw,qx,qy\n0,1,0,0\n",
     ", line 1: the header has no column \"qz\" named in --columns (its columns: t, qw, qx, qy)"),
    ("columns", "csv", "t,qw,qx,qy,qz\n0,1,0,0,0\n1,1,0,0\n",
     ", line 3: expected 5 columns as in the header, got 4"),
    ("empty", "tum", "", " holds no sample: an empty file?"),
    ("binary", "tum", "0 0 0 0 0 0 0 1\n\x00\x01\x02\n", ", line 2: a NUL byte: this is a binary file"),
    ("latin1", "tum", b"0 0 0 0 0 0 0 1\n# caf\xe9\n", ", line 2: not valid UTF-8 (byte \\xe9 at column 6)"),
    ("long", "tum", "0 0 0 0 0 0 0 1\n" + "7" * (10 << 20) + "\n",
     ", line 2: the line is longer than 1048576 bytes"),
    ("jsonl", "jsonl", "{\"t\": 0, \"quat\": [1, 0, 0]}\n", ", line 1: \"quat\" must be an array of 4 numbers"),
    ("npy", "npy", npy_bytes([[0, 1, 0, 0, 0]])[:-3], ": the header's shape (1, 5) needs 40 bytes of data, the file holds 37 (truncated)"),
]


@case
def corrupt_files_get_one_line_each():
    with tempfile.TemporaryDirectory() as d:
        for name, fmt, text, message in BAD:
            path = write(d, name + (".npy" if fmt == "npy" else ".txt"), text)
            args = ["convert", "--from-file", path, "--format", fmt, "--to", "quat"]
            if fmt == "csv":
                args += ["--columns", json.dumps({"time": "t", "quat": ["qw", "qx", "qy", "qz"]})]
            if fmt == "npy":
                args += ["--columns", json.dumps({"time": 0, "quat": [1, 2, 3, 4]})]
            if fmt == "kitti":
                args += ["--rate", "10"]
            code, out, err = run(*args)
            check(code == 1 and out == "" and err.count("\n") == 1,
                  f"{name}: exit {code}, stdout {out[:200]!r}, stderr {err[:300]!r}")
            check(err.startswith("rotviz convert: error: " + path) and message in err, f"{name}: expected {path + message!r}, got {err!r}")


@case
def auto_refuses_to_guess_a_quaternion_order():
    with tempfile.TemporaryDirectory() as d:
        csv = write(d, "plain.csv", "t,a,b,c,d\n0,1,0,0,0\n")
        expect_one_line_error("convert", "--from-file", csv, "--to", "quat", code=1,
                              contains=["a CSV file's quaternion order is not guessed"])
        npy = write(d, "q.npy", npy_bytes([[1, 0, 0, 0]]))
        expect_one_line_error("convert", "--from-file", npy, "--to", "quat", "--rate", "1", code=1,
                              contains=["an N x 4 array's quaternion order is not guessed"])
        out, _ = expect_ok("convert", "--from-file", npy, "--to", "quat", "--rate", "1",
                           "--columns", '{"quat": [3, 0, 1, 2]}')
        check(lines_of(out) == [{"t": 0, "quat": [0, 1, 0, 0]}], out)


@case
def usage_errors_exit_2():
    with tempfile.TemporaryDirectory() as d:
        path = write(d, "log.txt", "0 0 0 0 0 0 0 1\n")
        for extra, text in [
                (["--format", "rosbag"], "--format: unknown format \"rosbag\""),
                (["--at", "0:1"], "--at must be A:B:STEP"),
                (["--at", "1:0:0.1"], "--at must be A:B:STEP"),
                (["--at", "0:1:0"], "--at must be A:B:STEP"),
                (["--rate", "-3"], "--rate must be a number > 0"),
                (["--rate", "2", "--at", "0:1:0.5"], "give --at or --rate, not both"),
                (["--at", "0:1e9:1e-6"], "asks for more than 10000000 times"),
                (["--format", "csv", "--columns", "{\"quat\": "], "--columns: malformed JSON"),
                (["--format", "csv", "--columns", "{\"quat\": [\"a\"]}"], "must list 4 columns")]:
            code, out, err = run("convert", "--from-file", path, "--to", "quat", *extra)
            check(code == 2 and out == "" and text in err and "Run 'rotviz convert --help'" in err,
                  f"{extra}: exit {code}, stderr {err!r}")
        code, out, err = run("convert", "--format", "tum", "--to", "quat")
        check(code == 2 and "go with --from-file FILE" in err, err)
        expect_one_line_error("convert", "--from-file", os.path.join(d, "absent.txt"), "--format",
                              "tum", "--to", "quat", code=1, contains=["cannot open"])


@case
def real_tum_log():
    path = os.path.join(cli_test.SOURCE, "..", "shared", "data", "tum-fr1-xyz-groundtruth.txt")
    if not os.path.exists(path):
        raise Skip(path + " is absent")
    out, err = expect_ok("convert", "--from-file", path, "--to", "quat,euler:ZYX")
    got = lines_of(out)
    check(err == "" and len(got) == 3000, f"{len(got)} lines, stderr {err!r}")
    with open(path) as f:
        rows = [line.split() for line in f if line.strip() and not line.startswith("#")]
    t0 = float(rows[0][0])
    for line, row in zip(got, rows):
        check(abs(line["t"] - (float(row[0]) - t0)) < 1e-6, f"{line['t']} vs {row[0]}")
        qx, qy, qz, qw = map(float, row[4:])
        n = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
        same_rotation(line["quat"], [qw / n, qx / n, qy / n, qz / n], 1e-15, f"line {row}")
    out, _ = expect_ok("convert", "--from-file", path, "--to", "quat", "--rate", "30")
    check(len(out.splitlines()) == int(got[-1]["t"] * 30) + 1, "--rate 30 over the whole log")


def write_scene(d, data, name="scene.json", elements=None):
    """A scene whose rotation track `imu` is the data block `data`, as long as its log."""
    scene = {"name": "log", "timeline": {"duration": "data", "fps": 10, "tracks": [
        {"rotation": "imu", "data": data}]},
        "elements": elements or [{"type": "frame", "rotation": {"track": "imu"}}]}
    write(d, name, json.dumps(scene))
    return os.path.join(d, name)


@case
def data_tracks_read_only_inside_the_scene_folder():
    """A scene from a stranger reads no file outside its own folder: not an absolute path, not
    one through "..", not one through a symbolic link leading out (output/confinement.hpp);
    `--data` is the user's own and read as given."""
    log = "0 0 0 0 0 0 0 1\n1 0 0 0 0.70710678118654757 0 0 0.70710678118654757\n"
    with tempfile.TemporaryDirectory() as top:
        d = os.path.join(top, "scene")
        os.mkdir(d)
        write(top, "outside.txt", log)
        write(d, "log.txt", log)
        os.symlink(os.path.join(top, "outside.txt"), os.path.join(d, "link.txt"))
        png = os.path.join(top, "out.png")
        expect_ok("render", write_scene(d, {"file": "log.txt"}), "--size", "160x90", "-q",
                  "-o", png)
        check(os.path.exists(png), "the confined log renders")
        os.remove(png)
        for name in ("/etc/passwd", "../outside.txt", "link.txt"):
            expect_one_line_error("render", write_scene(d, {"file": name, "format": "tum"}),
                                  "--size", "160x90", "-o", png,
                                  contains=["scene.json.timeline.tracks[0].data",
                                            "leads outside the scene file's folder",
                                            "a scene reads only the files beside or below it"])
            check(not os.path.exists(png), f"{name}: nothing written")
        expect_ok("render", write_scene(d, {"file": "/etc/passwd"}), "--data",
                  os.path.join(top, "outside.txt"), "--size", "160x90", "-q", "-o", png)


@case
def trajectory_renders_the_tum_log_without_a_scene_file():
    """`rotviz render trajectory --data LOG` as a still (the log's end), one time (--frame), a
    contact sheet, an animation, SVG and PDF; describe names the log and its length."""
    path = os.path.join(cli_test.SOURCE, "..", "shared", "data", "tum-fr1-xyz-groundtruth.txt")
    if not os.path.exists(path):
        raise Skip(path + " is absent")
    out, _ = expect_ok("describe", "trajectory", "--data", path)
    check("rotation track body: the log " in out and "3000 samples from 0 s to 30.0" in out and
          "timeline: 904 frames at 30 fps" in out, out)
    with tempfile.TemporaryDirectory() as d:
        for name, extra in [("still.png", []), ("at10s.png", ["--frame", "300"]),
                            ("still.svg", []), ("still.pdf", []),
                            ("sheet.png", ["--sheet", "0:904:150", "--size", "320x180"]),
                            ("flight.mp4", ["--size", "320x180"])]:
            target = os.path.join(d, name)
            expect_ok("render", "trajectory", "--data", path, *extra, "-q", "-o", target,
                      timeout=300)
            check(os.path.getsize(target) > 1000, f"{name}: {os.path.getsize(target)} bytes")


@case
def a_figure_of_a_log_replays_from_its_png_alone():
    """The PNG of a figure drawn from a log records the track's samples (a "samples" data block),
    so `render --from-png` makes the same file again without the log: for the trajectory
    preset's own log, for --data, and for a scene file whose log is then deleted."""
    log = os.path.join(cli_test.SOURCE, "examples", "tum-fr1-xyz-first200.txt")
    with tempfile.TemporaryDirectory() as d:
        with open(log) as f:
            write(d, "log.txt", f.read())
        scene = write_scene(d, {"file": "log.txt", "format": "tum", "window": [1, 5]})
        for name, args in [("preset", ["trajectory"]), ("data", ["trajectory", "--data", log]),
                           ("scene", [scene])]:
            first, again = os.path.join(d, name + ".png"), os.path.join(d, name + "-again.png")
            expect_ok("render", *args, "--size", "320x180", "-q", "-o", first)
            if name == "scene":
                os.remove(os.path.join(d, "log.txt"))
            expect_ok("render", "--from-png", first, "-q", "-o", again)
            with open(first, "rb") as a, open(again, "rb") as b:
                check(a.read() == b.read(), f"{name}: the replayed PNG differs")


if __name__ == "__main__":
    try:
        sys.exit(cli_test.main(CASES, __doc__))
    except Skip as e:
        print("SKIP:", e, file=sys.stderr)
        sys.exit(77)
