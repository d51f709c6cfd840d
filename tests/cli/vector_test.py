#!/usr/bin/python3
"""Vector figures (issue 14): SVG, PDF and PDF + LaTeX from the display list.

Usage: vector_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
Each preset's SVG (rsvg-convert) and PDF (pdftoppm) rasterized at the PNG's size against the PNG
drawn with labels=false title=false readout=false: IoU of the non-background pixels >= 0.9, of
each axis colour's region >= 0.8. Occlusion is checked in the SVG itself against analytic scenes.
Only the standard library (PNGs decoded with zlib) and poppler, librsvg, pdflatex.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test  # noqa: E402  (the shared helpers)
from cli_test import check, expect_ok, expect_one_line_error  # noqa: E402

CASES = {}
W, H = 640, 360
PRESETS = ["axis-angle", "composition", "euler-branches", "euler-gimbal", "euler-gimbal-family",
           "euler-xyz-rpy", "euler-zyz", "exp-map-sphere", "fixed-point-rotation",
           "interpolation-sphere", "no-free-lunch", "quaternion-double-cover", "rotating-frame",
           "sphere-atlas"]


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def decode_png(path):
    """An 8-bit RGB or RGBA non-interlaced PNG as (width, height, rows of RGB over white)."""
    width, height, rows = cli_test.png_pixels(path)
    out = []
    for row in rows:
        rgb = bytearray(width * 3)
        for x in range(width):
            r, g, b, a = row[4 * x:4 * x + 4]
            for k, v in enumerate((r, g, b)):  # straight alpha over white
                rgb[3 * x + k] = (v * a + 255 * (255 - a)) // 255
        out.append(bytes(rgb))
    return width, height, out


def classes(rows):
    """Per pixel: non-background, and red/green/blue dominant (the axis colours)."""
    ink, red, green, blue = set(), set(), set(), set()
    for y, row in enumerate(rows):
        for x in range(len(row) // 3):
            r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
            if min(r, g, b) > 235:
                continue
            ink.add((x, y))
            top, second = sorted((r, g, b))[2], sorted((r, g, b))[1]
            if top - second < 20:  # grey, or between two hues
                continue
            (red if top == r else green if top == g else blue).add((x, y))
    return ink, red, green, blue


def iou(a, b):
    return len(a & b) / max(1, len(a | b))


def compare_preset(name):
    with tempfile.TemporaryDirectory() as d:
        args = ["--set", "labels=false", "--set", "title=false", "--size", f"{W}x{H}", "-q"]
        if name != "euler-gimbal-family" and name not in ("euler-branches", "exp-map-sphere",
                                                          "interpolation-sphere", "sphere-atlas"):
            args += ["--set", "readout=false"]
        png, svg, pdf = (os.path.join(d, "fig." + e) for e in ("png", "svg", "pdf"))
        expect_ok("render", name, "-o", png, *args)
        expect_ok("render", name, "-o", svg, *args)
        expect_ok("render", name, "-o", pdf, *args)
        check(b"<image" not in open(svg, "rb").read(), "the SVG embeds a raster image")
        check(b"/Subtype /Image" not in open(pdf, "rb").read(), "the PDF embeds a raster image")
        svg_png, pdf_png = os.path.join(d, "svg.png"), os.path.join(d, "pdf")
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                        svg_png], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                        str(H), pdf, pdf_png], check=True)
        reference = classes(decode_png(png)[2])
        report = []
        for label, path in (("svg", svg_png), ("pdf", pdf_png + ".png")):
            width, height, rows = decode_png(path)
            check((width, height) == (W, H), f"{label} rasterized at {width}x{height}")
            got = classes(rows)
            scores = [iou(a, b) for a, b in zip(reference, got)]
            report.append(f"{label} ink {scores[0]:.3f} x {scores[1]:.3f} y {scores[2]:.3f} "
                          f"z {scores[3]:.3f}")
            check(scores[0] >= 0.9, f"{name} {label}: IoU of the figure {scores[0]:.3f} < 0.9")
            for axis, s, region in zip("xyz", scores[1:], reference[1:]):
                if len(region) >= 50:  # an axis colour the figure shows
                    check(s >= 0.8, f"{name} {label}: IoU of {axis}'s colour {s:.3f} < 0.8")
        print(name, "; ".join(report))


for _preset in PRESETS:
    CASES["iou_" + _preset.replace("-", "_")] = (lambda p: lambda: compare_preset(p))(_preset)


def scene_file(d, elements, name="occlusion"):
    scene = {"name": name, "title": "", "description": "occlusion test",
             "camera": {"projection": "orthographic", "azimuth": 0, "elevation": 0,
                        "distance": 5, "fov": "60 * deg", "target": [0, 0, 0]},
             "elements": elements}
    path = os.path.join(d, name + ".json")
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def svg_paths(path, primitive):
    """The point lists of the SVG paths drawn for scene primitive `primitive`."""
    text = open(path).read()
    out = []
    for m in re.finditer(r'<path data-primitive="(\d+)"( data-hidden="1")? d="([^"]*)"([^>]*)>', text):
        if int(m.group(1)) != primitive:
            continue
        nums = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?", m.group(3))]
        out.append({"points": list(zip(nums[0::2], nums[1::2])), "hidden": bool(m.group(2)),
                    "attrs": m.group(4)})
    return out


SCALE = (H / 2) / (5 * math.tan(math.radians(30)))  # pixels per unit of the orthographic view


@case
def axis_behind_opaque_sphere():
    """A line behind an opaque unit sphere is hidden exactly for |y| < 1 (1 px)."""
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "sphere", "radius": 1, "color": "#888888"},
            {"type": "tube", "radius": 0.02, "color": "x", "points": [[-2, -3, 0], [-2, 3, 0]]}])
        svg = os.path.join(d, "f.svg")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")
        xs = sorted(x for p in svg_paths(svg, 1) for x, _ in p["points"])
        check(xs, "the line is not drawn at all")
        left = max(x for x in xs if x < W / 2)
        right = min(x for x in xs if x > W / 2)
        want_left, want_right = W / 2 - SCALE, W / 2 + SCALE
        print(f"hidden run {left:.2f}..{right:.2f}, analytic {want_left:.2f}..{want_right:.2f}")
        check(abs(left - want_left) <= 1 and abs(right - want_right) <= 1,
              f"hidden run {left:.2f}..{right:.2f} px, analytic {want_left:.2f}..{want_right:.2f}")
        check(min(xs) < W / 2 - 2.5 * SCALE and max(xs) > W / 2 + 2.5 * SCALE,
              "the visible parts of the line are missing")


@case
def interlocking_rings_hide_each_other():
    """Ring A (in the screen plane) and ring B through it: each hides the other once."""
    s2 = 1 / math.sqrt(2)
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "ring", "radius": 1, "normal": [1, 0, 0], "thickness": 0.03, "color": "x"},
            {"type": "ring", "radius": 0.6, "center": [0, 1, 0], "normal": [s2, 0, s2],
             "thickness": 0.03, "color": "y"}])
        svg = os.path.join(d, "f.svg")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")

        def near(x, y, a, b):  # distance from (x, y) to the segment a-b
            dx, dy = b[0] - a[0], b[1] - a[1]
            t = max(0, min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / max(1e-12, dx * dx + dy * dy)))
            return math.hypot(x - a[0] - t * dx, y - a[1] - t * dy)

        def missing(primitive, curve):
            runs = [p["points"] for p in svg_paths(svg, primitive)]
            gaps = []
            for k in range(720):
                x, y = curve(2 * math.pi * k / 720)
                if not any(near(x, y, r[i], r[i + 1]) < 1.5 for r in runs for i in range(len(r) - 1)):
                    gaps.append((x, y))
            return gaps

        # Screen: x = W/2 + world y · SCALE, y = H/2 − world z · SCALE (eye on +x).
        ring_a = missing(0, lambda t: (W / 2 + SCALE * math.cos(t), H / 2 - SCALE * math.sin(t)))
        # B: (0,1,0) + 0.6 (cos t (0,1,0) + sin t (−1,0,1)/√2); at the top (z > 0) behind A.
        ring_b = missing(1, lambda t: (W / 2 + SCALE * (1 + 0.6 * math.cos(t)),
                                       H / 2 - SCALE * 0.6 * math.sin(t) * s2))
        check(ring_a and ring_b, f"a ring is never hidden: A {len(ring_a)}, B {len(ring_b)} gaps")
        check(all(y > H / 2 for _, y in ring_a), f"A hidden where B is behind it: {ring_a[:3]}")
        check(all(y < H / 2 for _, y in ring_b), f"B hidden where it is in front: {ring_b[:3]}")
        print(f"A hidden at {len(ring_a)} of 720 points (below), B at {len(ring_b)} (above)")


@case
def hidden_curve_dashed_behind_occluder():
    """A show_hidden curve behind a translucent occluder is dashed and faint there, solid outside."""
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "sphere", "radius": 1, "color": "#c9d8ec66", "occluder": True},
            {"type": "tube", "radius": 0.02, "color": "x", "hidden": True,
             "points": [[-2, -3, 0], [-2, 3, 0]]}])
        svg = os.path.join(d, "f.svg")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")
        paths = svg_paths(svg, 1)
        dashed = [p for p in paths if p["hidden"]]
        check(dashed, "no dashed run")
        for p in dashed:
            check("stroke-dasharray" in p["attrs"] and "stroke-opacity" in p["attrs"],
                  "the hidden run is not dashed and faint: " + p["attrs"])
            for x, _ in p["points"]:
                check(abs(x - W / 2) <= SCALE + 1, f"dashed at x={x:.1f}, outside the sphere")
        solid = [x for p in paths if not p["hidden"] for x, _ in p["points"]]
        check(solid and all(abs(x - W / 2) >= SCALE - 1 for x in solid),
              "a solid part lies behind the occluder")


@case
def text_is_text():
    with tempfile.TemporaryDirectory() as d:
        pdf, svg = os.path.join(d, "f.pdf"), os.path.join(d, "f.svg")
        expect_ok("render", "euler-zyz", "-o", pdf, "-q")
        expect_ok("render", "euler-zyz", "-o", svg, "-q")
        text = subprocess.run(["pdftotext", pdf, "-"], capture_output=True, text=True,
                              check=True).stdout
        for word in ("Z-Y-Z Euler angles", "Rot(z, φ)", "θ", "ψ", "φ = 55°"):
            check(word in text, f"pdftotext misses {word!r}: {text!r}")
        s = open(svg, encoding="utf-8").read()
        check("<text" in s and "Z-Y-Z Euler angles" in s, "the SVG has no <text> title")


def latex_doc(d, name):
    doc = os.path.join(d, "doc.tex")
    with open(doc, "w") as f:
        f.write("\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{color}\n"
                "\\usepackage[paperwidth=20in,paperheight=12in,margin=0pt]{geometry}\n"
                "\\pagestyle{empty}\\parindent=0pt\n\\begin{document}\n"
                f"\\input{{{name}.pdf_tex}}\n\\end{{document}}\n")
    return doc


@case
def latex_overlay_compiles():
    """\\input{fig.pdf_tex} compiles; labels land within 2 px (96 dpi) of the PNG's layout."""
    with tempfile.TemporaryDirectory() as d:
        expect_ok("render", "euler-zyz", "-o", os.path.join(d, "fig.pdf"), "--latex", "-q")
        expect_ok("render", "euler-zyz", "-o", os.path.join(d, "fig.svg"), "-q")
        tex = open(os.path.join(d, "fig.pdf_tex"), encoding="utf-8").read()
        for math_label in ("$\\theta$", "$x'''$", "$\\varphi$", "$\\psi$"):
            check(math_label in tex, f"{math_label} missing from the overlay")
        plain = subprocess.run(["pdftotext", os.path.join(d, "fig.pdf"), "-"],
                               capture_output=True, text=True, check=True).stdout
        check(not plain.strip(), f"the PDF under the overlay has text: {plain!r}")
        doc = latex_doc(d, "fig")
        p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", doc],
                           cwd=d, capture_output=True, text=True, errors="replace", timeout=120)
        check(p.returncode == 0, "pdflatex failed:\n" + p.stdout[-2000:])
        # Label anchors in the PNG's layout (the SVG's <text>, from the same layout code) against
        # the words pdftotext finds in the typeset page (1 bp = 96/72 px).
        bbox = subprocess.run(["pdftotext", "-bbox", os.path.join(d, "doc.pdf"), "-"],
                              capture_output=True, text=True, check=True).stdout
        words = [(float(m.group(1)), float(m.group(2)), m.group(3)) for m in re.finditer(
            r'<word xMin="([\d.]+)" yMin="[\d.]+" xMax="[\d.]+" yMax="([\d.]+)">([^<]*)</word>',
            bbox)]
        svg = open(os.path.join(d, "fig.svg"), encoding="utf-8").read()
        labels = [(float(x), float(y), t) for x, y, t in re.findall(
            r'<text xml:space="preserve" x="([\d.]+)" y="([\d.]+)" font-family="DejaVu Serif"'
            r'[^>]*>([^<]*)</text>', svg)]
        for name in ("θ", "φ", "ψ"):
            want = [(x, y) for x, y, t in labels if t == name]
            got = [(x * 96 / 72, y * 96 / 72) for x, y, t in words if t == name]
            check(want and got, f"label {name}: layout {want}, typeset {got}")
            x0, y0 = want[0]
            dx = min(abs(gx - x0) for gx, _ in got)
            print(f"{name}: left edge {dx:.2f} px from the PNG's layout")
            check(dx <= 2, f"label {name} typeset {dx:.2f} px from where the PNG has it")


@case
def vector_bad_input():
    with tempfile.TemporaryDirectory() as d:
        svg = os.path.join(d, "f.svg")
        expect_one_line_error("render", "euler-zyz", "-o", svg, "--latex", code=2,
                              contains=("--latex",))
        expect_one_line_error("render", "euler-zyz", "-o", svg, "--transparent", code=2,
                              contains=("--transparent",))
        expect_one_line_error("render", "euler-zyz", "-o", os.path.join(d, "f.pdf"),
                              "--supersample", "2", code=2, contains=("--supersample",))
        expect_one_line_error("render", "euler-zyz", "-o", svg, "--format", "pdf", code=2,
                              contains=("--format",))
        blocker = os.path.join(d, "file")
        open(blocker, "w").close()
        expect_one_line_error("render", "euler-zyz", "-o", os.path.join(blocker, "f.pdf"),
                              "--latex", code=2)
        check(sorted(os.listdir(d)) == ["file"], f"something was written: {os.listdir(d)}")


if __name__ == "__main__":
    sys.exit(cli_test.main(CASES, __doc__))
