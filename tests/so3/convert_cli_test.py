#!/usr/bin/python3
"""End-to-end tests of `rotviz convert` (issue 3 items 6 and 8), run by ctest:

    /usr/bin/python3 tests/so3/convert_cli_test.py path/to/rotviz

Outputs are checked independently of rotviz's own code, with Debian's scipy/numpy: every
produced matrix against scipy's matrix of the input, every Euler answer by rebuilding R with
scipy's from_euler, every range against the conventions of design.md.
"""
import json
import math
import os
import subprocess
import sys
import unittest

import numpy as np
from scipy.spatial.transform import Rotation

ROTVIZ = sys.argv.pop(1) if len(sys.argv) > 1 else "build/rotviz"
SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS += [s.lower() for s in SEQS]
ALL_KINDS = "matrix,quat,rotvec,axis-angle," + ",".join("euler:" + s for s in SEQS)
PI = math.pi


def run(args, stdin=""):
    p = subprocess.run([ROTVIZ, "convert"] + args, input=stdin.encode(), capture_output=True,
                       timeout=60)
    return p.returncode, p.stdout.decode(), p.stderr.decode()


def stream(lines, to=ALL_KINDS, extra=()):
    code, out, err = run(["--to", to] + list(extra), "".join(l + "\n" for l in lines))
    return code, [json.loads(l) for l in out.splitlines()], err


def geodesic(a, b):
    return (Rotation.from_matrix(np.asarray(a)).inv() * Rotation.from_matrix(np.asarray(b))).magnitude()


def rot_of(line):
    """scipy's rotation for an input line (independent of rotviz)."""
    d = json.loads(line)
    if "quat" in d:
        w, x, y, z = d["quat"]
        return Rotation.from_quat([x, y, z, w])
    if "rotvec" in d:
        return Rotation.from_rotvec(d["rotvec"])
    if "axis_angle" in d:
        u = np.asarray(d["axis_angle"]["axis"], float)
        return Rotation.from_rotvec(u / np.linalg.norm(u) * d["axis_angle"]["angle"])
    if "euler" in d:
        return Rotation.from_euler(d["euler"]["seq"], d["euler"]["angles"])
    return Rotation.from_matrix(d["matrix"])


def exact_ortho(m):
    m = np.asarray(m, dtype=np.longdouble)
    return float(np.linalg.norm(m.T @ m - np.eye(3, dtype=np.longdouble)))


def input_lines():
    rng = np.random.default_rng(5)
    lines = []
    for i, r in enumerate(Rotation.random(60, random_state=9)):
        x, y, z, w = r.as_quat()
        lines.append(json.dumps({"quat": [w, x, y, z], "id": i}))
        lines.append(json.dumps({"matrix": r.as_matrix().tolist(), "id": "m%d" % i}))
        lines.append(json.dumps({"rotvec": r.as_rotvec().tolist()}))
    for phi in [0.0, 1e-15, 1e-9, 1e-6, PI - 1e-6, PI - 1e-12, PI - 1e-15, PI]:
        for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, -2]):
            lines.append(json.dumps({"axis_angle": {"axis": axis, "angle": phi}}))
            lines.append(json.dumps({"rotvec": (np.asarray(axis) / np.linalg.norm(axis) * phi).tolist()}))
    for seq in SEQS:
        proper = seq[0] == seq[2]
        for mid in ([0.0, PI] if proper else [-PI / 2, PI / 2]):
            for delta in [0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3]:
                a, c = rng.uniform(-PI, PI, 2)
                b = mid + (-delta if mid > 0 else delta)
                lines.append(json.dumps({"euler": {"seq": seq, "angles": [a, b, c]}}))
    for k in range(4):  # multiples of 90 degrees
        lines.append(json.dumps({"euler": {"seq": "xyz", "angles": [k * PI / 2, PI / 2, -k * PI / 2]}}))
    return lines


class Contract(unittest.TestCase):
    def test_stream_all_kinds_independently_checked(self):
        lines = input_lines()
        code, out, err = stream(lines)
        self.assertEqual(code, 0, err)
        self.assertEqual(len(out), len(lines))
        tol = 1e-8
        for line, o in zip(lines, out):
            d = json.loads(line)
            self.assertNotIn("error", o, line)
            if "id" in d:
                self.assertEqual(o["id"], d["id"])
            ref = rot_of(line).as_matrix()
            m = o["matrix"]
            self.assertLess(exact_ortho(m), 1e-14, line)
            self.assertLess(geodesic(m, ref), 1e-13, line)
            w, x, y, z = o["quat"]
            self.assertGreaterEqual(w, 0.0)
            self.assertAlmostEqual(math.sqrt(w * w + x * x + y * y + z * z), 1.0, delta=1e-15)
            self.assertLess(geodesic(Rotation.from_quat([x, y, z, w]).as_matrix(), ref), 1e-13)
            rv = np.asarray(o["rotvec"])
            self.assertLessEqual(np.linalg.norm(rv), PI, line)
            self.assertLess(geodesic(Rotation.from_rotvec(rv).as_matrix(), ref), 1e-13, line)
            aa = o["axis_angle"]
            self.assertTrue(0.0 <= aa["angle"] <= PI)
            if aa["axis"] is None:
                self.assertEqual(aa["angle"], 0.0)
            else:
                u = np.asarray(aa["axis"])
                self.assertAlmostEqual(np.linalg.norm(u), 1.0, delta=1e-15)
                self.assertLess(geodesic(Rotation.from_rotvec(u * aa["angle"]).as_matrix(), ref), 1e-13)
                if aa["alternate_axis"] is not None:
                    self.assertEqual(aa["alternate_axis"], [-c + 0.0 for c in aa["axis"]])
                    self.assertGreater(aa["angle"], PI - 1e-15)
            self.assertEqual(sorted(o["euler"]), sorted(SEQS))
            for seq, e in o["euler"].items():
                a = e["angles"]
                proper = seq[0] == seq[2]
                self.assertTrue(-PI <= a[0] <= PI and -PI <= a[2] <= PI, (seq, a))
                if proper:
                    self.assertTrue(0 <= a[1] <= PI, (seq, a))
                else:
                    self.assertTrue(-PI / 2 <= a[1] <= PI / 2, (seq, a))
                err = geodesic(Rotation.from_euler(seq, a).as_matrix(), ref)
                d = e["distance_to_singularity"]
                self.assertGreaterEqual(d, 0.0)
                if e["singular"]:
                    self.assertLessEqual(d, tol)
                    self.assertLessEqual(err, d + 1e-13, (line, seq))
                    self.assertIsNone(e["alternate"])
                    self.assertEqual(a[2], 0.0)
                    fam = e["family"]
                    sign = 1 if fam["combination"] == "first+third" else -1
                    self.assertIn(fam["combination"], ("first+third", "first-third"))
                    for t in (-1.0, 0.4, 2.5):  # every member of the family is the same R
                        member = [fam["value"] - sign * t, a[1], t]
                        self.assertLess(geodesic(Rotation.from_euler(seq, member).as_matrix(), ref),
                                        d + 1e-13, (line, seq, fam))
                else:
                    self.assertGreater(d, tol)
                    self.assertLess(err, 1e-13, (line, seq))
                    self.assertIsNone(e["family"])
                    alt = e["alternate"]
                    self.assertTrue(-PI <= alt[0] <= PI and -PI <= alt[2] <= PI)
                    self.assertLess(geodesic(Rotation.from_euler(seq, alt).as_matrix(), ref), 1e-13)

    def test_degrees_in_and_out(self):
        rad = ['{"euler":{"seq":"ZYZ","angles":[0.5,1.0,-2.0]}}', '{"rotvec":[3.141592653589793,0,0]}',
               '{"axis_angle":{"axis":[0,1,0],"angle":1.2}}', '{"quat":[1,0,0,0]}']
        deg = ['{"euler":{"seq":"ZYZ","angles":[%r,%r,%r]}}' % tuple(math.degrees(v) for v in (0.5, 1.0, -2.0)),
               '{"rotvec":[180,0,0]}', '{"axis_angle":{"axis":[0,1,0],"angle":%r}}' % math.degrees(1.2),
               '{"quat":[1,0,0,0]}']
        to = "quat,rotvec,axis-angle,euler:ZYZ,euler:xyz"
        c1, o1, _ = stream(rad, to)
        c2, o2, _ = stream(deg, to, ["--degrees"])
        self.assertEqual((c1, c2), (0, 0))
        for a, b in zip(o1, o2):
            np.testing.assert_allclose(a["quat"], b["quat"], atol=1e-15)
            np.testing.assert_allclose(np.degrees(a["rotvec"]), b["rotvec"], atol=1e-12)
            self.assertLessEqual(np.linalg.norm(b["rotvec"]), 180.0)
            self.assertAlmostEqual(math.degrees(a["axis_angle"]["angle"]), b["axis_angle"]["angle"], delta=1e-12)
            for s in ("ZYZ", "xyz"):
                np.testing.assert_allclose(np.degrees(a["euler"][s]["angles"]), b["euler"][s]["angles"], atol=1e-11)
                self.assertAlmostEqual(math.degrees(a["euler"][s]["distance_to_singularity"]),
                                       b["euler"][s]["distance_to_singularity"], delta=1e-11)
                for v in b["euler"][s]["angles"]:
                    self.assertLessEqual(abs(v), 180.0)

    def test_singularity_tolerance_flag(self):
        line = ['{"euler":{"seq":"ZYZ","angles":[0.3,1e-6,0.5]}}']
        _, o, _ = stream(line, "euler:ZYZ")
        self.assertFalse(o[0]["euler"]["ZYZ"]["singular"])
        self.assertAlmostEqual(o[0]["euler"]["ZYZ"]["distance_to_singularity"], 1e-6, delta=1e-20)
        _, o, _ = stream(line, "euler:ZYZ", ["--singularity-tolerance", "1e-5"])
        e = o[0]["euler"]["ZYZ"]
        self.assertTrue(e["singular"])
        self.assertEqual(e["family"]["combination"], "first+third")
        self.assertAlmostEqual(e["family"]["value"], 0.8, delta=1e-6)
        self.assertEqual(e["angles"][1:], [0, 0])
        # With --degrees the tolerance is in degrees too: 1e-6 rad = 5.7e-5 deg.
        _, o, _ = stream(['{"euler":{"seq":"ZYZ","angles":[10,5.7e-5,20]}}'], "euler:ZYZ",
                         ["--degrees", "--singularity-tolerance", "1e-4"])
        self.assertTrue(o[0]["euler"]["ZYZ"]["singular"])
        self.assertAlmostEqual(o[0]["euler"]["ZYZ"]["family"]["value"], 30.0, delta=1e-3)
        self.assertEqual(run(["--to", "quat", "--singularity-tolerance", "-1"], "")[0], 2)

    def test_exact_singularities_and_ambiguities(self):
        _, o, _ = stream(['{"matrix":[[0,-1,0],[1,0,0],[0,0,1]]}', '{"matrix":[[1,0,0],[0,-1,0],[0,0,-1]]}',
                          '{"matrix":[[1,0,0],[0,1,0],[0,0,1]]}'], "axis-angle,euler:ZYZ,euler:XYZ")
        zyz = o[0]["euler"]["ZYZ"]  # Rz(90): ZYZ gimbal lock with exact middle angle 0
        self.assertEqual(zyz["angles"], [1.5707963267948966, 0, 0])
        self.assertTrue(zyz["singular"])
        self.assertEqual(zyz["distance_to_singularity"], 0)
        self.assertEqual(zyz["family"], {"combination": "first+third", "value": 1.5707963267948966})
        xyz = o[0]["euler"]["XYZ"]
        self.assertFalse(xyz["singular"])
        self.assertEqual(xyz["angles"], [0, 0, 1.5707963267948966])
        aa = o[1]["axis_angle"]  # Rx(pi): u and -u
        self.assertEqual(aa["angle"], PI)
        self.assertEqual(aa["axis"], [1, 0, 0])
        self.assertEqual(aa["alternate_axis"], [-1, 0, 0])
        self.assertEqual(o[1]["euler"]["ZYZ"]["family"]["combination"], "first-third")
        self.assertEqual(o[2]["axis_angle"], {"axis": None, "angle": 0, "alternate_axis": None})

    def test_project_and_orthonormalize(self):
        noisy = [[1, 2e-7, 0], [0, 1, 0], [0, 0, 1]]
        far = [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]
        code, o, _ = stream([json.dumps({"matrix": noisy}), json.dumps({"matrix": far}),
                             json.dumps({"matrix": far, "project": True}),
                             json.dumps({"matrix": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]})], "matrix")
        self.assertEqual(code, 1)
        self.assertLess(exact_ortho(o[0]["matrix"]), 1e-15)
        self.assertIn("error", o[1])
        self.assertIn("0.1", o[1]["error"])  # its orthogonality error, and the determinant
        self.assertIn("det = 1", o[1]["error"])
        self.assertLess(exact_ortho(o[2]["matrix"]), 1e-14)
        # Projection is the nearest rotation: scipy's polar factor of the same matrix.
        u, _, vt = np.linalg.svd(np.asarray(far, float))
        np.testing.assert_allclose(o[2]["matrix"], u @ vt, atol=1e-15)
        self.assertIn("det = -1", o[3]["error"])


class BadInput(unittest.TestCase):
    CASES = [
        ('{"quat":[1,0,0]}', "4 numbers"),
        ('{"quat":[1,0,0,0,0]}', "4 numbers"),
        ('{"rotvec":[1,2]}', "3 numbers"),
        ('{"matrix":[[1,0,0],[0,1,0]]}', "3 rows"),
        ('{"matrix":[[1,0,0],[0,1],[0,0,1]]}', "matrix[1]"),
        ('{"quat":["1",0,0,0]}', "must be a number"),
        ('{"rotvec":[true,0,0]}', "must be a number"),
        ('{"euler":{"seq":"ZYZ","angles":[1,null,2]}}', "must be a number"),
        ('{"quat":[NaN,0,0,1]}', "NaN"),
        ('{"rotvec":[Infinity,0,0]}', "infinite"),
        ('{"rotvec":[1e999,0,0]}', "infinite"),
        ('{"quat":[0,0,0,0]}', "norm 0"),
        ('{"quat":[0.0,-0.0,0e5,0]}', "norm 0"),
        ('{"axis_angle":{"axis":[0,0,0],"angle":0.5}}', "zero axis"),
        ('{"axis_angle":{"axis":[1,0,0]}}', "angle"),
        ('{"euler":{"seq":"ABC","angles":[1,2,3]}}', "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ xyz"),
        ('{"euler":{"seq":"ZZY","angles":[1,2,3]}}', "valid sequences"),
        ('{"euler":{"seq":"Zyz","angles":[1,2,3]}}', "valid sequences"),
        ('{"matrix":[[1,0,0],[0,1,0],[0,0,2]]}', "det = 2"),
        ('{"matrix":[[2,0,0],[0,1,0],[0,0,1]]}', "||R^T R - I||_F = 3"),
        ('{"quat":[1,0,0,0]', "malformed JSON at column"),
        ('{quat:[1,0,0,0]}', "malformed JSON at column 2"),
        ('{"quat":[1,0,0,0]} x', "malformed JSON"),
        ('{"quat":[01,0,0,0]}', "malformed JSON"),
        ('{"quat":[1,0,0,0],"quat":[1,0,0,0]}', "duplicate key"),
        ('[1,0,0,0]', "JSON object"),
        ('{}', "no rotation"),
        ('{"quat":[1,0,0,0],"rotvec":[0,0,0]}', "exactly one"),
        ('{"quaternion":[1,0,0,0]}', "unknown key"),
        ('{"matrix":[[1,0,0],[0,1,0],[0,0,1]],"project":"yes"}', "project"),
        ('', "empty line"),
        ('[' * 100000, "malformed JSON"),
        ('{"rotvec":[1,0,0],"id":"\xff"}', "UTF-8"),
        ('{"quat": [1' + ' ' * (1 << 20) + ',0,0,0]}', "longer than 1048576 bytes"),
    ]

    def test_each_bad_line_gives_one_error_line_and_the_rest_go_on(self):
        lines = []
        for bad, _ in self.CASES:
            lines += [bad, '{"quat":[1,0,0,0],"id":%d}' % len(lines)]
        data = "".join(l + "\n" for l in lines).encode("utf-8", "surrogateescape")
        data = data.replace("\xff".encode("utf-8"), b"\xff")  # a raw invalid byte
        p = subprocess.run([ROTVIZ, "convert", "--to", "quat"], input=data, capture_output=True, timeout=60)
        self.assertEqual(p.returncode, 1)
        out = [json.loads(l) for l in p.stdout.decode().splitlines()]
        self.assertEqual(len(out), len(lines))
        for k, (bad, expect) in enumerate(self.CASES):
            err, ok = out[2 * k], out[2 * k + 1]
            self.assertIn("error", err, bad)
            self.assertEqual(err["line"], 2 * k + 1)
            self.assertIn(expect, err["error"], bad)
            self.assertNotIn("\n", err["error"])
            self.assertEqual(ok, {"id": 2 * k, "quat": [1, 0, 0, 0]})

    def test_endless_line_is_not_held_in_memory(self):
        # 256 MiB without a newline, then one good line: answered in turn within 320 MiB of
        # address space (rotviz and its libraries take about 200), because the long line is
        # skipped as it arrives, not accumulated. ASan's shadow memory needs more: no limit there.
        data = b"x" * (256 << 20) + b'\n{"quat":[1,0,0,0]}\n' + b"[" * (3 << 20)
        limit = [] if "ASAN_OPTIONS" in os.environ else ["prlimit", "--as=%d" % (320 << 20)]
        p = subprocess.run(limit + [ROTVIZ, "convert", "--to", "quat"], input=data,
                           capture_output=True, timeout=120)
        self.assertEqual(p.returncode, 1, p.stderr)
        out = [json.loads(l) for l in p.stdout.decode().splitlines()]
        self.assertEqual(out, [{"error": "the line is longer than 1048576 bytes", "line": 1},
                               {"quat": [1, 0, 0, 0]},
                               {"error": "the line is longer than 1048576 bytes", "line": 3}])

    def test_error_line_echoes_the_id(self):
        _, o, _ = stream(['{"quat":[0,0,0,0],"id":{"frame":7}}'], "quat")
        self.assertEqual(o[0], {"error": o[0]["error"], "line": 1, "id": {"frame": 7}})


class CommandLine(unittest.TestCase):
    def test_exit_codes(self):
        self.assertEqual(run(["--to", "quat"], '{"quat":[1,0,0,0]}\n')[0], 0)
        self.assertEqual(run(["--to", "quat"], "")[0], 0)
        self.assertEqual(run(["--to", "quat"], '{"quat":[0,0,0,0]}\n')[0], 1)
        for args in (["--to", "quaternion"], [], ["--to", "euler"], ["--to", "euler:ABC"],
                     ["--to", "quat", "--bogus"], ["--to", "quat", "1", "2"],
                     ["--from", "quat", "--to", "matrix", "1", "0", "0"],
                     ["--from", "quat", "--to", "matrix", "1", "0", "x", "0"],
                     ["--from", "euler:QQQ", "--to", "matrix", "1", "0", "0"],
                     ["--from", "spin", "--to", "matrix", "1"],
                     ["--to", "quat", "--singularity-tolerance", "abc"]):
            code, out, err = run(args, "")
            self.assertEqual(code, 2, args)
            self.assertIn("error", err)
        code, _, err = run(["--to", "euler:ABC"])
        self.assertIn("ZYZ", err)
        code, _, err = run(["--to", "spin"])
        self.assertIn("axis-angle", err)

    def test_single_rotation_text_and_json(self):
        code, out, err = run(["--from", "euler:ZYZ", "--to", "matrix,quat,euler:ZYZ", "--degrees", "30", "0", "45"])
        self.assertEqual(code, 0, err)
        self.assertIn("SINGULAR", out)
        self.assertIn("first+third = 75", out)
        code, out, _ = run(["--from", "rotvec", "--to", ALL_KINDS, "--json", "0.1", "-0.2", "0.3"])
        self.assertEqual(code, 0)
        single = json.loads(out)
        _, o, _ = stream(['{"rotvec":[0.1,-0.2,0.3]}'])
        self.assertEqual(single, o[0])
        code, out, _ = run(["--from", "matrix", "--to", "quat", "--json", "0", "-1", "0", "1", "0", "0", "0", "0", "1"])
        np.testing.assert_allclose(json.loads(out)["quat"], [math.sqrt(0.5), 0, 0, math.sqrt(0.5)], atol=1e-16)
        code, out, _ = run(["--from", "axis-angle", "--to", "rotvec", "--json", "--degrees", "0", "0", "2", "90"])
        np.testing.assert_allclose(json.loads(out)["rotvec"], [0, 0, 90], atol=1e-13)
        code, out, err = run(["--from", "quat", "--to", "matrix", "0", "0", "0", "0"])
        self.assertEqual(code, 1)
        self.assertIn("norm 0", err)

    def test_crlf_and_missing_final_newline(self):
        code, out, _ = run(["--to", "quat"], '{"quat":[1,0,0,0]}\r\n{"quat":[0,1,0,0]}')
        self.assertEqual(code, 0)
        self.assertEqual([json.loads(l) for l in out.splitlines()],
                         [{"quat": [1, 0, 0, 0]}, {"quat": [0, 1, 0, 0]}])


def strict_lines(data):
    """The output bytes as lines: strict UTF-8 (no surrogates, no overlong forms), split at '\\n'
    only, each line parsed by Python's json (refusing NaN and Infinity, which are not JSON)."""
    text = data.decode("utf-8", errors="strict")
    assert text == "" or text.endswith("\n"), "the output does not end in a newline"
    def no_constant(name):
        raise ValueError("not JSON: " + name)
    return [json.loads(l, parse_constant=no_constant) for l in text[:-1].split("\n")] if text else []


class Utf8(unittest.TestCase):
    """Issue 18: every output line is strict UTF-8 JSON whatever the input bytes."""

    GOOD = [1.0, 0.1, -0.3, 0.2]
    # Invalid UTF-8: overlong forms, surrogates, beyond U+10FFFF, stray bytes, truncated at the end.
    INVALID = [b"\xc0\xaf", b"\xc1\xbf", b"\xe0\x80\xaf", b"\xf0\x80\x80\xaf", b"\xed\xa0\x80",
               b"\xed\xbf\xbf", b"\xed\xa0\xbd\xed\xb8\x80", b"\xf4\x90\x80\x80", b"\xf5\x80\x80\x80",
               b"\xff", b"\xfe", b"\x80", b"\xbf\xbf", b"\xe2\x82", b"\xf0\x9f\x98", b"\xc3"]

    @staticmethod
    def random_utf8(rng, n):
        """n random characters of 1 to 4 UTF-8 bytes, U+FFFD and characters beyond the BMP among them."""
        chars = []
        for _ in range(n):
            k = rng.randrange(6)
            if k == 0:
                cp = rng.randrange(0x20, 0x7F)
            elif k == 1:
                cp = rng.randrange(0x80, 0x800)
            elif k == 2:
                cp = rng.choice([rng.randrange(0x800, 0xD800), rng.randrange(0xE000, 0x10000)])
            elif k == 3:
                cp = rng.randrange(0x10000, 0x110000)
            elif k == 4:
                cp = 0xFFFD
            else:
                cp = rng.choice([0xE9, 0x3B8, 0x1F600, 0x10FFFF])
            chars.append(chr(cp))
        return "".join(chars).encode("utf-8")

    def check_stream(self, lines, to="quat"):
        """Feeds the byte lines; checks every answer is strict JSON, numbered right, and that the
        good lines (those starting with b'{"id":') are converted. Returns the answers."""
        data = b"".join(l + b"\n" for l in lines)
        p = subprocess.run([ROTVIZ, "convert", "--to", to], input=data, capture_output=True,
                           timeout=60)
        self.assertIn(p.returncode, (0, 1), p.stderr)
        p.stderr.decode("utf-8")  # strict
        answers = strict_lines(p.stdout)
        self.assertEqual(len(answers), len(lines))
        for n, (line, a) in enumerate(zip(lines, answers), start=1):
            if line.startswith(b'{"id":'):
                self.assertNotIn("error", a, line)
                self.assertEqual(a["id"], json.loads(line)["id"])
                q = np.asarray(self.GOOD) / np.linalg.norm(self.GOOD)
                np.testing.assert_allclose(a["quat"], q, rtol=0, atol=1e-15)
            else:
                self.assertIn("error", a, line)
                self.assertEqual(a["line"], n, line)
        return answers

    def good(self, n):
        return json.dumps({"id": n, "quat": self.GOOD}).encode()

    def test_random_bytes(self):
        import random
        rng = random.Random(18)
        lines = []
        for n in range(300):
            if n % 3 == 0:
                lines.append(self.good(n))
            else:
                b = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 80)))
                b = b.replace(b"\n", b"").lstrip(b" \t") or b"\xff"
                lines.append(b"\xff" + b if b.startswith(b'{"id":') else b)
        self.check_stream(lines)

    def test_random_valid_utf8(self):
        import random
        rng = random.Random(19)
        lines = []
        for n in range(300):
            text = self.random_utf8(rng, rng.randrange(1, 40))
            lines.append([self.good(n), text,
                          b'{"quat":[1,0,0,0' + text + b']}',
                          b'{"' + text + b'":[1,0,0,0]}'][n % 4])
        answers = self.check_stream(lines)
        # A bad character is quoted whole: the message holds the very character the line had.
        a = self.check_stream([b'\xc3\xa9{"quat":[1,0,0,0]}', b'{"quat":[1,0,0,\xf0\x9f\x98\x80]}',
                               b'\xef\xbf\xbd'])
        self.assertIn("unexpected character '\u00e9'", a[0]["error"])
        self.assertIn("column 1", a[0]["error"])
        self.assertIn("'\U0001F600'", a[1]["error"])
        self.assertIn("column 16", a[1]["error"])
        self.assertIn("'\uFFFD'", a[2]["error"])
        self.assertGreater(sum("error" in x for x in answers), 200)

    def test_ids_with_any_character_are_echoed(self):
        lines = [json.dumps({"id": s, "quat": self.GOOD}, ensure_ascii=a).encode()
                 for s in ["θ", "\uFFFD", "\U0001F600", "\U0010FFFF", "tab\there", "é" * 100]
                 for a in (True, False)]
        lines += [b'{"id": [1, \t{"a" : "\xc3\xa9"}],"quat":[1.0,0.1,-0.3,0.2]}']
        self.check_stream(lines)
        # An id that is not JSON (NaN) is refused rather than echoed into the output.
        a = self.check_stream([b'{"quat":[1,0,0,0],"id":NaN}', b'{"quat":[1,0,0,0],"id":[-Infinity]}'])
        self.assertTrue(all("id" not in x for x in a))

    def test_invalid_sequences(self):
        lines = []
        for n, bad in enumerate(self.INVALID):
            lines += [self.good(n), bad, b'{"quat":[1,0,0,0]}' + bad, b'{"quat":[1,0,0,0],"id":"' + bad + b'"}',
                      b'{"qu' + bad + b'at":[1,0,0,0]}', b'"' + bad + b'"']
        answers = self.check_stream(lines, to=ALL_KINDS)
        # A lone invalid byte is named as the text \xNN, with its column.
        for n, bad in enumerate(self.INVALID):
            a = answers[6 * n + 1]["error"]
            self.assertIn("not valid UTF-8", a)
            self.assertIn("byte \\x%02x at column 1" % bad[0], a)
            self.assertIn("column 19", answers[6 * n + 2]["error"])
        # Truncated at the very end of the input (no final newline).
        p = subprocess.run([ROTVIZ, "convert", "--to", "quat"], input=self.good(1) + b"\n\xe2\x82",
                           capture_output=True, timeout=60)
        a = strict_lines(p.stdout)
        self.assertEqual(len(a), 2)
        self.assertEqual(a[1]["line"], 2)
        self.assertIn("\\xe2 at column 1", a[1]["error"])

    def test_usage_errors_quote_bytes_printably(self):
        p = subprocess.run([ROTVIZ, "convert", "--to", b"quat,\xff\xc3\xa9\x1b[31m"],
                           capture_output=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        err = p.stderr.decode("utf-8")
        self.assertIn('unknown kind "\\xff\u00e9\\x1b[31m"', err)
        self.assertEqual(err.count("\n"), 2)  # the message and the --help hint
        p = subprocess.run([ROTVIZ, "convert", "--from", "quat", "--to", "quat", "--json", "1", "0",
                            "0", b"\xed\xa0\x80"], capture_output=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn('value "\\xed\\xa0\\x80" is not a number', p.stderr.decode("utf-8"))


if __name__ == "__main__":
    unittest.main(verbosity=1)
