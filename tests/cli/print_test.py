#!/usr/bin/python3
"""CLI tests of print quality (issue 7, item 3) and of a timeline scene file (item 1):
--supersample, --dpi (pHYs), the rotviz:scene record and `render --from-png`.

Usage: print_test.py ROTVIZ SOURCE_DIR CASE   (cli_test.py's runner, with these cases too)
Only the standard library; PNG chunks are read by hand (cli_test.py's helpers).
"""
import json
import os
import struct
import sys
import tempfile
import zlib

import cli_test
from cli_test import case, check, expect_ok, expect_one_line_error, png_header, png_pixels, read


def chunks(path):
    """[(type, data)] of a PNG file, each CRC checked."""
    data, at, out = read(path), 8, []
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        crc = struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0]
        check(zlib.crc32(kind + body) == crc, f"{path}: bad CRC in {kind}")
        out.append((kind, body))
        at += 12 + length
    return out


def itxt(path, keyword):
    for kind, body in chunks(path):
        if kind == b"iTXt" and body.startswith(keyword.encode() + b"\0"):
            # keyword NUL, compression flag, method, language NUL, translated keyword NUL, text
            rest = body[len(keyword) + 1:]
            check(rest[0] == 0, "the record must be uncompressed")
            language_end = rest.index(b"\0", 2)
            translated_end = rest.index(b"\0", language_end + 1)
            return rest[translated_end + 1:].decode("utf-8")
    return None


def write_png(path, width, height, rgba_rows, text_chunks=()):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    raw = b"".join(b"\0" + row for row in rgba_rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
                b"".join(chunk(b"iTXt", t) for t in text_chunks) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


@case
def supersample_and_dpi():
    with tempfile.TemporaryDirectory() as d:
        plain, fine = os.path.join(d, "plain.png"), os.path.join(d, "fine.png")
        expect_ok("render", "rotating-frame", "--size", "96x64", "-q", "-o", plain)
        expect_ok("render", "rotating-frame", "--size", "96x64", "--supersample", "3", "--dpi", "300",
                  "-q", "-o", fine)
        check(png_header(fine) == (96, 64, 8, 2), f"supersampled size {png_header(fine)}")
        phys = [body for kind, body in chunks(fine) if kind == b"pHYs"]
        # 300 dots per inch = 300 / 0.0254 = 11811.02 pixels per metre, unit 1 (metre).
        check(phys == [struct.pack(">IIB", 11811, 11811, 1)], f"pHYs {phys}")
        default = [body for kind, body in chunks(plain) if kind == b"pHYs"]
        check(default == [struct.pack(">IIB", 3780, 3780, 1)], f"default 96 dpi pHYs {default}")
        # The background stays white and the content differs only at antialiased edges.
        _, _, a = png_pixels(plain)
        _, _, b = png_pixels(fine)
        check(tuple(b[0][0:4]) == (255, 255, 255, 255), "supersampled corner not white")
        differing = sum(1 for y in range(64) for x in range(96 * 4) if abs(a[y][x] - b[y][x]) > 3)
        check(0 < differing < 0.2 * 96 * 64 * 4, f"{differing} channel values differ")
        expect_one_line_error("render", "rotating-frame", "--supersample", "5", "-o", fine,
                              contains=("--supersample",), code=2)
        expect_one_line_error("render", "rotating-frame", "--supersample", "4", "--size", "5000x100",
                              "-o", fine, contains=("20000x400", "16384"), code=2)
        expect_one_line_error("render", "rotating-frame", "--supersample", "4", "--size", "4000x3000",
                              "-o", fine, contains=("8192x8192",), code=2)
        expect_one_line_error("render", "rotating-frame", "--dpi", "0", "-o", fine,
                              contains=("--dpi",), code=2)


@case
def from_png_renders_the_same_figure():
    with tempfile.TemporaryDirectory() as d:
        scene = os.path.join(d, "mine.json")
        with open(os.path.join(cli_test.SOURCE, "assets", "scenes", "rotating-frame.json")) as f:
            text = f.read()
        with open(scene, "w") as f:
            f.write(text)
        first = os.path.join(d, "first.png")
        args = ("--size", "120x80", "--set", "angle=200", "--degrees", "--set", "axis=0,1,1",
                "--frame", "17", "--transparent", "--supersample", "2", "--dpi", "150")
        expect_ok("render", scene, *args, "-q", "-o", first)
        record = json.loads(itxt(first, "rotviz:scene"))
        check(record["scene"] == json.loads(text), "the record does not hold the scene itself")
        check(record["set"] == ["angle=200", "axis=0,1,1"] and record["degrees"] is True, str(record))
        check((record["frame"], record["size"], record["transparent"], record["supersample"],
               record["dpi"]) == (17, "120x80", True, 2, 150), str(record))
        os.remove(scene)  # the figure needs nothing but itself
        again = os.path.join(d, "again.png")
        expect_ok("render", "--from-png", first, "-q", "-o", again)
        check(png_pixels(again) == png_pixels(first), "--from-png gave other pixels")
        check(read(again) == read(first), "--from-png gave another file")
        # A strip, and a preset.
        strip = os.path.join(d, "strip.png")
        expect_ok("render", "euler-gimbal", "--strip", "0,120", "--size", "64x48", "-q", "-o", strip)
        expect_ok("render", "--from-png", strip, "-q", "-o", again)
        check(png_header(again) == (128, 48, 8, 2) and png_pixels(again) == png_pixels(strip),
              "--from-png of a strip gave other pixels")
        check(json.loads(itxt(strip, "rotviz:scene"))["origin"] == "euler-gimbal", "origin")
        # Every frame of a sequence records its own frame, and renders again to the same file.
        seq = os.path.join(d, "seq")
        expect_ok("render", "rotating-frame", "--frames", "30:33", "--size", "96x64",
                  "--set", "angle=90", "--degrees", "-q", "-o", seq)
        for n in (30, 32):
            frame = os.path.join(seq, "frame_%05d.png" % n)
            record = json.loads(itxt(frame, "rotviz:scene"))
            check((record["frame"], record["set"], record["size"]) == (n, ["angle=90"], "96x64"),
                  str(record))
            expect_ok("render", "--from-png", frame, "-q", "-o", again)
            check(read(again) == read(frame), "--from-png of sequence frame %d gave another file" % n)
        # A gallery still, likewise.
        gallery = os.path.join(d, "gallery")
        expect_ok("gallery", "--stills", "--size", "96x64", "-q", "-o", gallery)
        still = os.path.join(gallery, "composition.png")
        check(json.loads(itxt(still, "rotviz:scene"))["origin"] == "composition", "gallery origin")
        expect_ok("render", "--from-png", still, "-q", "-o", again)
        check(read(again) == read(still), "--from-png of a gallery still gave another file")


@case
def from_png_errors():
    with tempfile.TemporaryDirectory() as d:
        bare = os.path.join(d, "bare.png")
        write_png(bare, 2, 1, [b"\xff\0\0\xff\0\xff\0\xff"])
        out = os.path.join(d, "out.png")
        expect_one_line_error("render", "--from-png", bare, "-o", out,
                              contains=("bare.png", "no rotviz:scene"), code=2)
        expect_one_line_error("render", "--from-png", os.path.join(d, "none.png"), "-o", out,
                              contains=("none.png",), code=2)
        bad = os.path.join(d, "bad.png")
        write_png(bad, 2, 1, [b"\0" * 8], [b"rotviz:scene\0\0\0\0\0" + b'{"scene": 3}'])
        expect_one_line_error("render", "--from-png", bad, "-o", out,
                              contains=("bad.png: rotviz:scene",), code=2)
        # A record larger than the reader's 1 MiB text limit is refused before its memory is taken.
        huge = os.path.join(d, "huge.png")
        write_png(huge, 2, 1, [b"\0" * 8], [b"rotviz:scene\0\0\0\0\0" + b" " * (2 << 20)])
        expect_one_line_error("render", "--from-png", huge, "-o", out, contains=("huge.png",), code=2)
        fig = os.path.join(d, "fig.png")
        expect_ok("render", "rotating-frame", "--size", "32x32", "-q", "-o", fig)
        expect_one_line_error("render", "--from-png", fig, "--set", "angle=1", "-o", out,
                              contains=("--from-png",), code=2)
        expect_one_line_error("render", "--from-png", fig, "rotating-frame", "-o", out, code=2)
        expect_one_line_error("render", "-o", out, contains=("--from-png",), code=2)
        check(not os.path.exists(out), "an output was written")


@case
def timeline_example_scene():
    """docs/timeline.md's example renders, with its tracks, to different frames."""
    scene = os.path.join(cli_test.SOURCE, "examples", "timeline.json")
    out, _ = expect_ok("describe", scene)
    check("121 frames at 30 fps" in out, "describe:\n" + out)
    with tempfile.TemporaryDirectory() as d:
        expect_ok("render", scene, "--frames", "0:3", "--size", "64x48",
                  "-q", "-o", d)
        check(sorted(os.listdir(d)) == ["frame_00000.png", "frame_00001.png", "frame_00002.png"],
              str(os.listdir(d)))
        still = os.path.join(d, "still.png")
        expect_ok("render", scene, "--frame", "60", "--size", "64x48", "-q", "-o", still)
        check(png_pixels(still) != png_pixels(os.path.join(d, "frame_00000.png")),
              "frame 60 looks like frame 0: the tracks do not animate")


if __name__ == "__main__":
    sys.exit(cli_test.main())
