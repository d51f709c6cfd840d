#!/usr/bin/python3
"""Vector figures (issue 14): SVG, PDF and PDF + LaTeX from the display list.

Usage: vector_test.py ROTVIZ SOURCE_DIR CASE   (one ctest test per CASE; `--list` prints them)
Each preset's SVG (rsvg-convert) and PDF (pdftoppm) rasterized at the PNG's size against the PNG
drawn with labels=false title=false readout=false: IoU of the non-background pixels >= 0.9, of
each axis colour's region >= 0.8. Occlusion is checked in the SVG itself against analytic scenes.
numpy, and poppler, librsvg, pdflatex.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_test  # noqa: E402  (the shared helpers)
from cli_test import check, expect_ok, expect_one_line_error  # noqa: E402

CASES = {}
W, H = 1280, 720  # the PNG's default size
PRESETS = ["axis-angle", "composition", "euler-branches", "euler-gimbal", "euler-gimbal-family",
           "euler-xyz-rpy", "euler-zyz", "exp-map-sphere", "fixed-point-rotation",
           "interpolation-sphere", "no-free-lunch", "quaternion-double-cover", "rotating-frame",
           "sphere-atlas"]
# The palette's colours of each axis (scene/color.cpp: body, muted world, trail) and its hue.
AXES = {"x": (("d62728", "e3a3a3", "ef8a8a"), 0, 20), "y": (("2ca02c", "a6cfa6", "8cca8c"), 120, 30),
        "z": (("1f5fd6", "a3b7e0", "8aa8ef"), 220, 25)}
# The presets' neutral tints (sphere grids, occluders, gimbal rings and their outlines, blue-grey
# like #a9b4c2) have saturations up to 0.146; the axis palette's least saturated colour, y-muted
# #a6cfa6, has 0.198. The bound lies in the middle of that gap, so that no colour a figure draws
# sits on it (at 0.12 the grids' flat strokes and their lit tubes fell on either side of it).
SATURATION = 0.17


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def rgb_over_white(path):
    """An 8-bit RGB or RGBA PNG as a height x width x 3 float array, straight alpha over white."""
    width, height, rows = cli_test.png_pixels(path)  # RGBA rows
    pixels = numpy.frombuffer(b"".join(rows), dtype=numpy.uint8).astype(float)
    pixels = pixels.reshape(height, width, 4)
    alpha = pixels[..., 3:4] / 255
    return pixels[..., :3] * alpha + 255 * (1 - alpha)


def classes(image):
    """Masks of the figure's ink and of each axis colour's region.

    Ink: a pixel more than 10 levels (4%) darker than the white background in some channel;
    fainter pixels are the rasterizers' antialiasing fringes (4x MSAA in the PNG, analytic
    coverage in cairo and librsvg), not the figure. An axis colour: ink whose hue is within the
    axis's window of the palette's hue and whose saturation (max - min) / max is at least
    SATURATION (lit and translucent shades keep the hue; greys, the black axis and white do not
    have one).
    """
    top, low = image.max(axis=2), image.min(axis=2)
    ink = low <= 245
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    spread = numpy.maximum(top - low, 1e-9)
    hue = 60 * numpy.where(top == r, ((g - b) / spread) % 6,
                           numpy.where(top == g, (b - r) / spread + 2, (r - g) / spread + 4))
    chromatic = ink & ((top - low) / numpy.maximum(top, 1) >= SATURATION)
    regions = {axis: chromatic & (numpy.abs((hue - centre + 180) % 360 - 180) <= window)
               for axis, (_, centre, window) in AXES.items()}
    return ink, regions


def iou(a, b):
    return float((a & b).sum()) / max(1, int((a | b).sum()))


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
        svg_text = open(svg, encoding="utf-8").read()
        check("<image" not in svg_text, "the SVG embeds a raster image")
        check(b"/Subtype /Image" not in open(pdf, "rb").read(), "the PDF embeds a raster image")
        # An axis colour is compared where the figure draws that axis's palette colours.
        drawn = [axis for axis, (colours, _, _) in AXES.items()
                 if any(f'="#{c}"' in svg_text for c in colours)]
        svg_png, pdf_png = os.path.join(d, "svg.png"), os.path.join(d, "pdf")
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                        svg_png], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                        str(H), pdf, pdf_png], check=True)
        reference_ink, reference = classes(rgb_over_white(png))
        report = []
        for label, path in (("svg", svg_png), ("pdf", pdf_png + ".png")):
            image = rgb_over_white(path)
            check(image.shape[:2] == (H, W), f"{label} rasterized at {image.shape[1]}x{image.shape[0]}")
            ink, regions = classes(image)
            score = iou(reference_ink, ink)
            report.append(f"{label} ink {score:.3f}")
            check(score >= 0.9, f"{name} {label}: IoU of the figure {score:.3f} < 0.9")
            for axis in drawn:
                if reference[axis].sum() < 50:  # too little of it to measure
                    continue
                s = iou(reference[axis], regions[axis])
                report[-1] += f" {axis} {s:.3f}"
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
def sphere_shading_matches_png():
    """The gradient of an opaque sphere takes the PNG's lit colours (mesh.frag's lighting on the
    CPU, vector/shading): inside the disc (away from its outline) the SVG's pixels are within 15
    levels of the PNG's on average (the sphere's flat colour is 19 levels off; one radial
    gradient cannot darken only the side away from the light), and its highlight is within a
    tenth of the radius of the PNG's."""
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [{"type": "sphere", "radius": 1, "color": "#4a90d9"}], "shading")
        png, svg, svg_png = (os.path.join(d, n) for n in ("f.png", "f.svg", "s.png"))
        expect_ok("render", path, "-o", png, "--size", f"{W}x{H}", "-q")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")
        check("<radialGradient" in open(svg, encoding="utf-8").read(), "the sphere is not shaded")
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                        svg_png], check=True)
        a, b = rgb_over_white(png), rgb_over_white(svg_png)
        y, x = numpy.mgrid[0:H, 0:W]
        inside = (x + 0.5 - W / 2) ** 2 + (y + 0.5 - H / 2) ** 2 < (0.9 * SCALE) ** 2
        mean = float(numpy.abs(a - b)[inside].mean())
        flat = float(numpy.abs(a - numpy.array([0x4a, 0x90, 0xd9]))[inside].mean())
        spots = [numpy.unravel_index(numpy.where(inside, image.sum(axis=2), -1).argmax(),
                                     inside.shape) for image in (a, b)]
        apart = float(numpy.hypot(*numpy.subtract(spots[0], spots[1])))
        print(f"mean difference {mean:.2f} levels (flat colour {flat:.2f}); "
              f"highlights {apart:.1f} px apart")
        check(mean <= 15, f"the shaded sphere differs from the PNG by {mean:.2f} levels on average")
        check(apart <= 0.1 * SCALE, f"the highlight is {apart:.1f} px from the PNG's")


@case
def side_beside_a_tube_shows():
    """A tube leaving another's start behind it shows its side as soon as it clears the other.

    Eye on +x, screen x = W/2 + y SCALE, y = H/2 - z SCALE. A: radius r = 0.05 along y. B: radius
    r, 0.06 behind A, rising as z = 0.15 y. B's middle is under A while 0.15 y < r (y < 0.33);
    its upper side, 0.7 r above its middle, clears A's silhouette once 0.15 y + 0.7 r > r
    (y > 0.10): from there B is drawn as its upper half, above A's middle.
    """
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "tube", "radius": 0.05, "color": "x", "points": [[0, 0, 0], [0, 2, 0]]},
            {"type": "tube", "radius": 0.05, "color": "y",
             "points": [[-0.06, 0, 0], [-0.06, 2, 0.3]]}])
        svg = os.path.join(d, "f.svg")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")
        # Beyond A's end (B's start, half a pixel before it, is not under A).
        points = [q for p in svg_paths(svg, 1) for q in p["points"] if q[0] > W / 2 + 1]
        check(points, "B is not drawn at all")
        first = (min(x for x, _ in points) - W / 2) / SCALE
        print(f"B drawn from y = {first:.3f} (its side clears A at 0.10, its middle at 0.33)")
        check(first < 0.2, f"B is drawn only from y = {first:.3f}: its side does not show")
        early = [(x, y) for x, y in points if x < W / 2 + 0.3 * SCALE]
        check(all(y < H / 2 - 0.03 * SCALE for _, y in early),
              f"B's half before y = 0.3 is not above A's middle: {early[:3]}")


def hue_counts(image, hues):
    """How many chromatic ink pixels (classes()'s rule) of `image` have each hue of `hues` (within
    30 degrees)."""
    top, low = image.max(axis=2), image.min(axis=2)
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    spread = numpy.maximum(top - low, 1e-9)
    hue = 60 * numpy.where(top == r, ((g - b) / spread) % 6,
                           numpy.where(top == g, (b - r) / spread + 2, (r - g) / spread + 4))
    chromatic = (low <= 245) & ((top - low) / numpy.maximum(top, 1) >= SATURATION)
    return [int((chromatic & (numpy.abs((hue - h + 180) % 360 - 180) <= 30)).sum()) for h in hues]


@case
def coincident_later_wins():
    """Coincident geometry by one rule (scene/coincidence.hpp): where two primitives draw the same
    surface, the later one wins, in the PNG and in the SVG and PDF alike.

    Two tubes of radius 0.05 along the same half circle (the second's points in the opposite
    order, so its facets turn another way, as two sphere-grid charts' shared meridian), red then
    blue; two straight tubes along one line (the second shorter), green then blue; two equal
    arrows, red then blue. Without the rule the depth test decides by the facets' phase and
    rounding (stripes of the first colour), or the first drawn wins (equal meshes). With it, the
    first colour is gone (at most 0.5% of the second's pixels, at the silhouettes, where a facet
    of the first may lie outside the second's), but for the longer tube's ends.
    """
    arc = [[0, math.cos(math.pi * k / 96), 0.2 + math.sin(math.pi * k / 96)] for k in range(97)]
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "tube", "radius": 0.05, "color": "#d62728", "points": arc},
            {"type": "tube", "radius": 0.05, "color": "#1f5fd6", "points": arc[::-1]},
            {"type": "tube", "radius": 0.05, "color": "#2ca02c",
             "points": [[0, -1.5, -0.6], [0, 1.5, -0.6]]},
            {"type": "tube", "radius": 0.05, "color": "#1f5fd6",
             "points": [[0, -1.2, -0.6], [0, 1.2, -0.6]]},
            {"type": "arrow", "radius": 0.03, "color": "#d62728",
             "from": [0, -1.5, -1.2], "to": [0, 1.5, -1.2]},
            {"type": "arrow", "radius": 0.03, "color": "#1f5fd6",
             "from": [0, -1.5, -1.2], "to": [0, 1.5, -1.2]}], "coincident")
        out = {}
        for ext in ("png", "svg", "pdf"):
            out[ext] = os.path.join(d, "f." + ext)
            expect_ok("render", path, "-o", out[ext], "--size", f"{W}x{H}", "-q")
        svg_png, pdf_png = os.path.join(d, "svg.png"), os.path.join(d, "pdf")
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", out["svg"],
                        "-o", svg_png], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                        str(H), out["pdf"], pdf_png], check=True)
        # Screen y = H/2 - z SCALE: the arc above z = 0.2 - 0.05, the line's tubes at z = -0.6,
        # the arrows at z = -1.2 (heads 0.078 in radius).
        split = int(H / 2 - 0.1 * SCALE)
        below = int(H / 2 + 0.9 * SCALE)
        report = []
        for label, raster in (("png", out["png"]), ("svg", svg_png), ("pdf", pdf_png + ".png")):
            image = rgb_over_white(raster)
            red, blue_arc = hue_counts(image[:split], (0, 220))
            green, blue_line = hue_counts(image[split:below], (120, 220))
            red_arrow, blue_arrow = hue_counts(image[below:], (0, 220))
            report.append(f"{label}: arc red {red} blue {blue_arc}, line green {green} "
                          f"blue {blue_line}, arrows red {red_arrow} blue {blue_arrow}")
            check(blue_arc > 0 and blue_line > 0 and blue_arrow > 0,
                  f"{label}: the later primitives are not drawn")
            for earlier, later, what in ((red, blue_arc, "tube"), (red_arrow, blue_arrow, "arrow")):
                check(earlier <= 0.005 * later,
                      f"{label}: the earlier {what} shows through the later one ({earlier} "
                      f"pixels of its colour against {later})")
            # The green segment is longer: its ends show beyond the blue one's (0.3 each side).
            ends = 2 * 0.3 * SCALE * 2 * 0.05 * SCALE
            check(green <= 1.3 * ends,
                  f"{label}: the earlier straight tube shows through the later one ({green} green "
                  f"pixels, its two ends alone about {ends:.0f})")
        print("; ".join(report))


@case
def coincident_later_wins_steep_in_depth():
    """The later of two coincident tubes wins in the SVG also where they run steeply in depth
    (sphere-atlas's shared meridian): along a line at 60 degrees to the screen, the depth changes
    across a 40-pixel piece by far more than the coincidence bias, and pieces sorted by their
    mean key alternated (docs/vector.md). The second tube's points run the other way, so the two
    curves are cut into pieces at different places. The earlier colour shows at most at the
    silhouettes (0.5% of the later's pixels).
    """
    line = [[-1.2 + 2.4 * k / 64, -0.7 + 1.4 * k / 64, 0.4 - 0.8 * k / 64] for k in range(65)]
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [
            {"type": "tube", "radius": 0.04, "color": "#d62728", "points": line},
            {"type": "tube", "radius": 0.04, "color": "#1f5fd6", "points": line[::-1]}],
            "steep")
        svg, svg_png = os.path.join(d, "f.svg"), os.path.join(d, "svg.png")
        expect_ok("render", path, "-o", svg, "--size", f"{W}x{H}", "-q")
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg,
                        "-o", svg_png], check=True)
        red, blue = hue_counts(rgb_over_white(svg_png), (0, 220))
        print(f"svg: red {red} blue {blue}")
        check(blue > 0, "the later tube is not drawn")
        check(red <= 0.005 * blue,
              f"the earlier tube shows through the later one ({red} red pixels against {blue})")


def hue_saturation(image):
    """Hue (degrees), saturation (max - min) / max and ink (classes()'s rule) of each pixel."""
    top, low = image.max(axis=2), image.min(axis=2)
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    spread = numpy.maximum(top - low, 1e-9)
    hue = 60 * numpy.where(top == r, ((g - b) / spread) % 6,
                           numpy.where(top == g, (b - r) / spread + 2, (r - g) / spread + 4))
    return hue, (top - low) / numpy.maximum(top, 1), low <= 245


def starter_figures(d):
    """The `rotviz new` starter scene rendered into `d` as PNG, SVG and PDF at W x H, and the
    PNG's saturated blue (the z' arrow's) as a mask."""
    scene = os.path.join(d, "starter.json")
    expect_ok("new", scene)
    png, svg, pdf = (os.path.join(d, "f." + e) for e in ("png", "svg", "pdf"))
    for out in (png, svg, pdf):
        expect_ok("render", scene, "-o", out, "--size", f"{W}x{H}", "-q")
    hue, sat, ink = hue_saturation(rgb_over_white(png))
    return png, svg, pdf, ink & (numpy.abs((hue - 220 + 180) % 360 - 180) <= 25) & (sat >= 0.5)


@case
def enclosed_world_axis_stays_inside():
    """The `rotviz new` starter: the world z axis (radius 0.013, muted #a3b7e0) runs inside the
    body's z' shaft (0.0192, #1f5fd6) and head. Not coincident (radii 0.68 apart): the thicker
    encloses it, in the PNG by geometry, in the vector figure by the enclosure rule
    (scene/coincidence.hpp), whatever the depth bias. Inside the PNG's saturated z' region (eroded
    by a pixel, away from the antialiased rim), at most 0.5% of the SVG's and PDF's pixels may be
    the world axis's pale blue, rasterized at 1x and at 4x (the region's box alone, against the
    1x region magnified). Before the rule: 190 of 1,140 at 1x, in stripes along the shaft."""
    def pale_blue(image):
        hue, sat, ink = hue_saturation(image)
        return ink & (numpy.abs((hue - 220 + 180) % 360 - 180) <= 25) & (sat >= SATURATION) & \
            (sat < 0.5)

    with tempfile.TemporaryDirectory() as d:
        png, svg, pdf, strong = starter_figures(d)
        strong &= (numpy.roll(strong, 1, 0) & numpy.roll(strong, -1, 0) &
                   numpy.roll(strong, 1, 1) & numpy.roll(strong, -1, 1))
        region = int(strong.sum())
        check(region > 500, f"the PNG's z' arrow is missing ({region} pixels)")
        ys, xs = numpy.nonzero(strong)
        x0, y0, w, h = int(xs.min()), int(ys.min()), int(xs.max()) - int(xs.min()) + 1, \
            int(ys.max()) - int(ys.min()) + 1
        svg_text = open(svg, encoding="utf-8").read()
        report = []
        for scale in (1, 4):
            # The box (x0, y0, w, h) of the page at `scale`: the SVG with that viewBox, the PDF
            # cropped by pdftoppm.
            box_svg, svg_png, pdf_png = (os.path.join(d, f"{n}{scale}") for n in ("b", "s", "p"))
            with open(box_svg + ".svg", "w", encoding="utf-8") as f:
                f.write(re.sub(r'width="[^"]*" height="[^"]*" viewBox="[^"]*"',
                               f'width="{w * scale}" height="{h * scale}" '
                               f'viewBox="{x0} {y0} {w} {h}"', svg_text, count=1))
            subprocess.run(["rsvg-convert", "-b", "white", box_svg + ".svg", "-o", svg_png],
                           check=True)
            subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W * scale),
                            "-scale-to-y", str(H * scale), "-x", str(x0 * scale), "-y",
                            str(y0 * scale), "-W", str(w * scale), "-H", str(h * scale), pdf,
                            pdf_png], check=True)
            inside = numpy.kron(strong[y0:y0 + h, x0:x0 + w],
                                numpy.ones((scale, scale), dtype=bool))
            for label, raster in (("svg", svg_png), ("pdf", pdf_png + ".png")):
                image = rgb_over_white(raster)
                check(image.shape[:2] == inside.shape,
                      f"{label} at {scale}x rasterized at {image.shape[1]}x{image.shape[0]}")
                count = int((inside & pale_blue(image)).sum())
                report.append(f"{label} {scale}x: {count} pale of {int(inside.sum())}")
                check(count <= 0.005 * inside.sum(),
                      f"{label} at {scale}x: the world z axis shows through the z' arrow "
                      f"({count} pale pixels of {int(inside.sum())})")
        print("; ".join(report))


def render_three(d, elements, camera, name="fills"):
    """A scene of `elements` seen by `camera` as PNG, SVG rasterized (rsvg-convert) and PDF
    rasterized (pdftoppm), all at W x H: three RGB arrays."""
    scene = {"name": name, "title": "", "description": "fills against the depth",
             "camera": camera, "elements": elements}
    path = os.path.join(d, name + ".json")
    with open(path, "w") as f:
        json.dump(scene, f)
    png, svg, pdf = (os.path.join(d, "f." + e) for e in ("png", "svg", "pdf"))
    for out in (png, svg, pdf):
        expect_ok("render", path, "-o", out, "--size", f"{W}x{H}", "-q")
    subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                    svg + ".png"], check=True)
    subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                    str(H), pdf, pdf], check=True)
    return [rgb_over_white(p) for p in (png, svg + ".png", pdf + ".png")]


def eroded(mask):
    return mask & numpy.roll(mask, 1, 0) & numpy.roll(mask, -1, 0) & numpy.roll(mask, 1, 1) & \
        numpy.roll(mask, -1, 1)


FILL_CAMERA = {"projection": "orthographic", "azimuth": "35 * deg", "elevation": "25 * deg",
               "distance": 5, "fov": "40 * deg", "target": [0, 0, 0.6]}  # a scene's own view


@case
def straight_shaft_has_no_notches():
    """The `rotviz new` starter's z' arrow (vertical on the page; its shaft is cut into ~40-pixel
    pieces for the paint order) rasterized at 4x: along the middle 60% of the shaft below its
    head, each row's blue ink (the sum over the shaft's columns of 1 - red / 255, in pixels)
    differs from the median row's by at most 0.1 pixel. Pieces that the paint order leaves next
    to each other are one stroke (vector/build_display_list.cpp, merge_pieces). Before, every
    joint (3 pixels where two antialiased butt ends overlap, and the disc joining them) was a
    notch: the largest deviation 0.557 pixel in the SVG; now 0."""
    with tempfile.TemporaryDirectory() as d:
        png, svg, pdf, strong = starter_figures(d)
        ys, xs = numpy.nonzero(strong)
        # The z' arrow: the strong blue's columns about its median, its rows above the origin.
        x0, x1 = int(numpy.median(xs)) - 12, int(numpy.median(xs)) + 13
        top, bottom = int(ys.min()), int(ys.max())
        a, b = 4 * int(top + 0.45 * (bottom - top)), 4 * int(top + 0.85 * (bottom - top))
        subprocess.run(["rsvg-convert", "-w", str(4 * W), "-h", str(4 * H), "-b", "white", svg,
                        "-o", svg + ".png"], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(4 * W),
                        "-scale-to-y", str(4 * H), pdf, pdf], check=True)
        report = []
        for label, raster in (("svg", svg + ".png"), ("pdf", pdf + ".png")):
            image = rgb_over_white(raster)
            rows = (1 - image[a:b, 4 * x0:4 * x1, 0] / 255).sum(axis=1)
            check(rows.min() > 10, f"{label}: the shaft is missing ({rows.min():.1f} px)")
            worst = float(numpy.abs(rows - numpy.median(rows)).max())
            report.append(f"{label} {worst:.3f}")
            check(worst <= 0.1, f"{label}: a notch of {worst:.3f} pixel along the shaft")
        print("largest deviation of a row's ink from the median (pixels): " + "; ".join(report))


@case
def segment_seen_end_on_shows_its_cap():
    """A segment is a capped cylinder: euler-gimbal at gimbal lock (sequence=ZYX, distance=0)
    shows the aircraft's fuselage nearly end-on, its end disc facing the viewer. Inside the PNG's
    grey hull region (saturation under 0.1, value 120 to 235; eroded by a pixel), white paper
    (every channel above 245) in the SVG and the PDF at most 0.5% of the region. Before, the
    fuselage was a butt-ended stroke: the disc's ellipse beyond its end was paper, 75 and 79
    pixels of 3,761 (2.0%, 2.1%); now 8 and 8 (a pixel's notch beside the axle in front)."""
    with tempfile.TemporaryDirectory() as d:
        args = ["--set", "sequence=ZYX", "--set", "distance=0", "--set", "labels=false",
                "--set", "title=false", "--size", f"{W}x{H}", "-q"]
        png, svg, pdf = (os.path.join(d, "f." + e) for e in ("png", "svg", "pdf"))
        for out in (png, svg, pdf):
            expect_ok("render", "euler-gimbal", "-o", out, *args)
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                        svg + ".png"], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                        str(H), pdf, pdf], check=True)
        image = rgb_over_white(png)
        _, sat, _ = hue_saturation(image)
        top = image.max(axis=2)
        hull = eroded((sat < 0.1) & (top >= 120) & (top <= 235))
        region = int(hull.sum())
        check(region > 300, f"the PNG's aircraft is missing ({region} pixels)")
        report = []
        for label, path in (("svg", svg + ".png"), ("pdf", pdf + ".png")):
            paper = hull & (rgb_over_white(path).min(axis=2) > 245)
            report.append(f"{label}: {int(paper.sum())} paper of {region}")
            check(paper.sum() <= 0.005 * region,
                  f"{label}: {int(paper.sum())} pixels of paper inside the hull's {region}")
        print("; ".join(report))


@case
def smaller_head_at_a_larger_tip_stays_hidden():
    """Fills are tested against the depth as curves are (vector/build_display_list.hpp):
    composition's rotation axis (grey #6b6b6b, thin, a smaller head) runs along z_D and ends at
    its tip, its head inside the blue one; the PNG shows blue all round the tip. Inside the PNG's
    blue regions (eroded by a pixel), grey pixels (saturation under SATURATION, darker than 200)
    in the SVG and the PDF at most 0.5% of the region. Before (heads painted whole, by the
    distance of their middle), the grey head lay over the blue one: 43 grey pixels of 1,797 in
    the SVG (2.4%); now none."""
    with tempfile.TemporaryDirectory() as d:
        args = ["--set", "labels=false", "--set", "title=false", "--size", f"{W}x{H}", "-q"]
        png, svg, pdf = (os.path.join(d, "f." + e) for e in ("png", "svg", "pdf"))
        for out in (png, svg, pdf):
            expect_ok("render", "composition", "-o", out, *args)
        subprocess.run(["rsvg-convert", "-w", str(W), "-h", str(H), "-b", "white", svg, "-o",
                        svg + ".png"], check=True)
        subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W), "-scale-to-y",
                        str(H), pdf, pdf], check=True)
        hue, sat, ink = hue_saturation(rgb_over_white(png))
        blue = eroded(ink & (numpy.abs((hue - 220 + 180) % 360 - 180) <= 25) & (sat >= 0.5))
        region = int(blue.sum())
        check(region > 500, f"the PNG's blue arrows are missing ({region} pixels)")
        report = []
        for label, path in (("svg", svg + ".png"), ("pdf", pdf + ".png")):
            image = rgb_over_white(path)
            _, s, _ = hue_saturation(image)
            grey = blue & (s < SATURATION) & (image.max(axis=2) < 200)
            report.append(f"{label}: {int(grey.sum())} grey of {region}")
            check(grey.sum() <= 0.005 * region,
                  f"{label}: the grey head shows over the blue one ({int(grey.sum())} grey "
                  f"pixels of {region})")
        print("; ".join(report))


@case
def heads_in_a_translucent_sphere_are_behind_it():
    """An arrow inside a translucent sphere (interpolation-sphere's body frame): the PNG fades its
    head by the sphere's front surface. The head's region (the PNG's red hue, eroded by a pixel;
    the shaft is thinner and mostly left out by the erosion, but the measure is the same for it)
    has in the SVG and the PDF a mean saturation within 0.1 of the PNG's. Before (the head painted
    by its middle's distance, nearer than the sphere's centre: after the sphere), the head was
    the unfaded red: saturation 0.572 in the SVG against the PNG's 0.360; now 0.377."""
    with tempfile.TemporaryDirectory() as d:
        png, svg, pdf = render_three(d, [
            {"type": "sphere", "center": [0, 0, 0.6], "radius": 1.0, "color": "#c8d4e880"},
            {"type": "arrow", "from": [0, 0, 0.6], "to": [0.45, -0.45, 0.9], "radius": 0.03,
             "color": "#d62728"}], FILL_CAMERA)
        hue, sat, ink = hue_saturation(png)
        red = ink & (numpy.abs((hue + 180) % 360 - 180) <= 20) & (sat >= SATURATION)
        red = eroded(eroded(red))
        region = int(red.sum())
        check(region > 200, f"the PNG's red arrow is missing ({region} pixels)")
        reference = float(sat[red].mean())
        report = [f"png saturation {reference:.3f}"]
        for label, image in (("svg", svg), ("pdf", pdf)):
            _, s, _ = hue_saturation(image)
            mean = float(s[red].mean())
            report.append(f"{label} {mean:.3f}")
            check(abs(mean - reference) <= 0.1,
                  f"{label}: the head's saturation {mean:.3f} against the PNG's {reference:.3f}")
        print(f"{region} pixels; " + "; ".join(report))


def raster_box(svg, pdf, d, box, scale):
    """The SVG's and PDF's box (x0, y0, w, h) of the page rasterized at `scale` (the SVG with that
    viewBox, the PDF cropped by pdftoppm), as two RGB arrays."""
    x0, y0, w, h = box
    text = open(svg, encoding="utf-8").read()
    box_svg, svg_png, pdf_png = (os.path.join(d, f"{n}{scale}") for n in ("box", "svgbox", "pdfbox"))
    with open(box_svg + ".svg", "w", encoding="utf-8") as f:
        f.write(re.sub(r'width="[^"]*" height="[^"]*" viewBox="[^"]*"',
                       f'width="{w * scale}" height="{h * scale}" viewBox="{x0} {y0} {w} {h}"',
                       text, count=1))
    subprocess.run(["rsvg-convert", "-b", "white", box_svg + ".svg", "-o", svg_png], check=True)
    subprocess.run(["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(W * scale),
                    "-scale-to-y", str(H * scale), "-x", str(x0 * scale), "-y", str(y0 * scale),
                    "-W", str(w * scale), "-H", str(h * scale), pdf, pdf_png], check=True)
    return rgb_over_white(svg_png), rgb_over_white(pdf_png + ".png")


@case
def ring_edge_on_has_no_cracks():
    """A ring seen nearly edge-on (radius 1, thickness 0.05, its plane 10 degrees from the view
    ray): where it turns round on screen its centre line runs almost along the view ray, and the
    depth shows the tube's own turn in front of the sample's capped front point (4 r). Before,
    the turn was hidden in splinters: wedges of background between pieces. Inside the PNG's ink
    (eroded by a pixel) about each turn, at most 0.5% of the SVG's and PDF's pixels at 4x may be
    background."""
    tilt = math.radians(10)
    with tempfile.TemporaryDirectory() as d:
        path = scene_file(d, [{"type": "ring", "radius": 1, "thickness": 0.05, "color": "y",
                               "normal": [math.sin(tilt), 0, math.cos(tilt)]}], "edge_on")
        png, svg, pdf = (os.path.join(d, "f." + e) for e in ("png", "svg", "pdf"))
        for out in (png, svg, pdf):
            expect_ok("render", path, "-o", out, "--size", f"{W}x{H}", "-q")
        ink = rgb_over_white(png).min(axis=2) <= 245
        ink &= (numpy.roll(ink, 1, 0) & numpy.roll(ink, -1, 0) & numpy.roll(ink, 1, 1) &
                numpy.roll(ink, -1, 1))
        report = []
        for side in (-1, 1):  # the two turns, at screen x = W/2 -+ SCALE
            x0 = int(W / 2 + side * SCALE) - 40
            box = (x0, int(H / 2) - 30, 80, 60)
            inside = numpy.kron(ink[box[1]:box[1] + box[3], x0:x0 + box[2]],
                                numpy.ones((4, 4), dtype=bool))
            check(inside.sum() > 1000, f"the PNG's ring is missing about x = {x0 + 40}")
            for label, image in zip(("svg", "pdf"), raster_box(svg, pdf, d, box, 4)):
                gaps = int((inside & (image.min(axis=2) > 245)).sum())
                report.append(f"{label} turn {side:+d}: {gaps} background of {int(inside.sum())}")
                check(gaps <= 0.005 * inside.sum(),
                      f"{label}: the ring's turn at x = {x0 + 40} has cracks ({gaps} background "
                      f"pixels of {int(inside.sum())})")
        print("; ".join(report))


@case
def label_positions_independent_of_size():
    """docs/text.md: a figure's text layout does not depend on --size. axis-angle's and
    composition's SVG text at 640x360, 1920x1080 and 3840x2160, scaled to 1280x720, lies within
    1% of the width of the 1280x720 one's, piece by piece. Before (text measured at each size's
    hinted widths), axis-angle's labels moved up to 242 px at 1920x1080, onto the figure."""
    def texts(path, scale):
        found = re.findall(r'<text[^>]*? x="([-\d.]+)" y="([-\d.]+)"[^>]*>([^<]*)<',
                           open(path, encoding="utf-8").read())
        return [(t, float(x) * scale, float(y) * scale) for x, y, t in found]

    with tempfile.TemporaryDirectory() as d:
        report = []
        for name in ("axis-angle", "composition"):
            layouts = {}
            for w, h in ((1280, 720), (640, 360), (1920, 1080), (3840, 2160)):
                svg = os.path.join(d, f"{name}-{w}.svg")
                expect_ok("render", name, "-o", svg, "--size", f"{w}x{h}", "-q")
                layouts[w] = texts(svg, W / w)
            base = layouts[1280]
            check(len(base) > 3, f"{name}: too few text pieces in the SVG ({len(base)})")
            for w, pieces in layouts.items():
                check([t for t, _, _ in pieces] == [t for t, _, _ in base],
                      f"{name} at width {w}: other text pieces than at 1280")
                worst = max(math.hypot(x - bx, y - by)
                            for (_, x, y), (_, bx, by) in zip(pieces, base))
                report.append(f"{name} {w}: {worst:.1f} px")
                check(worst <= 0.01 * W,
                      f"{name} at width {w}: a text piece lies {worst:.1f} px (at 1280 scale) "
                      f"from where it is at 1280x720")
        print("; ".join(report))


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
        # Each font-family names DejaVu first, then fallbacks ending in a generic family.
        families = set(re.findall(r'font-family="([^"]*)"', s))
        check(families, "the SVG's text names no font family")
        for f in families:
            check(f.startswith("DejaVu ") and
                  f.rsplit(",", 1)[-1].strip() in ("serif", "sans-serif", "monospace"),
                  f"font-family {f!r} has no fallback list ending in a generic family")
        # A single frame's -o names every format it can be.
        for bad in ("f.SVG", "noext"):
            expect_one_line_error("render", "euler-zyz", "-o", os.path.join(d, bad), code=2,
                                  contains=(".png", ".svg", ".pdf"))



@case
def two_line_label_is_two_lines():
    """A label "line1\\nline2" is two lines, a font size apart, in the SVG, the PDF and the
    LaTeX overlay, as in the PNG (before, one line "line1 line2" in the SVG)."""
    with tempfile.TemporaryDirectory() as d:
        s = scene_file(d, [{"type": "frame"},
                           {"type": "label", "at": [0, 0.5, 0], "text": "line1\nline2"}])
        svg, pdf = os.path.join(d, "f.svg"), os.path.join(d, "f.pdf")
        expect_ok("render", s, "-o", svg, "-q")
        expect_ok("render", s, "-o", pdf, "-q")
        lines = {t: (float(x), float(y)) for x, y, t in re.findall(
            r'<text xml:space="preserve" x="([\d.]+)" y="([\d.]+)"[^>]*>(line\d)</text>',
            open(svg, encoding="utf-8").read())}
        check(sorted(lines) == ["line1", "line2"], f"the SVG's label lines: {lines}")
        size = float(re.search(r'font-size="([\d.]+)"', open(svg, encoding="utf-8").read()[
            open(svg, encoding="utf-8").read().index(">line1<") - 400:]).group(1))
        dy = lines["line2"][1] - lines["line1"][1]
        check(lines["line1"][0] == lines["line2"][0] and size < dy < 1.5 * size,
              f"line2 is {dy} px under line1 (font {size} px em)")
        text = subprocess.run(["pdftotext", "-layout", pdf, "-"], capture_output=True, text=True,
                              check=True).stdout
        check(re.search(r"line1 *\n *line2", text), f"the PDF's text: {text!r}")
        expect_ok("render", s, "-o", pdf, "--latex", "-q")
        tex = open(pdf + "_tex", encoding="utf-8").read()
        check("$\\mathrm{line1}$" in tex and "$\\mathrm{line2}$" in tex,
              "the overlay misses a line")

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
    """\\input{fig.pdf_tex} compiles; labels land within 0.5 bp of where the overlay puts them."""
    with tempfile.TemporaryDirectory() as d:
        expect_ok("render", "euler-zyz", "-o", os.path.join(d, "fig.pdf"), "--latex", "-q")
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
        # Each label's left edge where the overlay puts it (its \\put, plus the white box's
        # padding when it has one) against the words pdftotext finds in the typeset page:
        # the figure is \\linewidth (20 in) wide.
        bbox = subprocess.run(["pdftotext", "-bbox", os.path.join(d, "doc.pdf"), "-"],
                              capture_output=True, text=True, check=True).stdout
        words = [(float(m.group(1)), m.group(2)) for m in re.finditer(
            r'<word xMin="([\d.]+)" yMin="[\d.]+" xMax="[\d.]+" yMax="[\d.]+">([^<]*)</word>',
            bbox)]
        width_pt = 20 * 72
        for name, math in (("θ", "\\theta"), ("φ", "\\varphi"), ("ψ", "\\psi")):
            puts = re.findall(r"\\put\(([\d.]+),[\d.]+\)\{\\makebox\(0,0\)\[lb\]\{\\smash\{"
                              r"[^\n]*?(?:\\fboxsep\}\{([\d.]+)\\unitlength\}[^\n]*)?"
                              r"\$" + re.escape(math) + r"\$", tex)
            got = [x for x, t in words if t == name]
            check(puts and got, f"label {name}: overlay {puts}, typeset {got}")
            for x, pad in puts:
                want = (float(x) + float(pad or 0)) * width_pt
                dx = min(abs(g - want) for g in got)
                print(f"{name}: left edge {dx:.2f} pt from where the overlay puts it")
                check(dx <= 0.5, f"label {name} typeset {dx:.2f} pt from its \\put")


def layout_words(pdf):
    """Per page: (page width, page height, [(xmin, ymin, xmax, ymax, text, line index)]) from
    pdftotext -bbox-layout (points, y down from the page's top)."""
    out = subprocess.run(["pdftotext", "-bbox-layout", pdf, "-"], capture_output=True, text=True,
                         check=True).stdout
    pages = []
    for page in re.finditer(r'<page width="([\d.]+)" height="([\d.]+)">(.*?)</page>', out, re.S):
        words, line_index = [], 0
        for line in re.finditer(r"<line [^>]*>(.*?)</line>", page.group(3), re.S):
            for m in re.finditer(r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" '
                                 r'yMax="([\d.]+)">([^<]*)</word>', line.group(1)):
                words.append((*map(float, m.groups()[:4]), m.group(5), line_index))
            line_index += 1
        pages.append((float(page.group(1)), float(page.group(2)), words))
    return pages


def latex_fit_failures(words, box_width, box_height):
    """What is wrong with one figure's typeset words: a word outside the figure's box (0, 0,
    box_width, box_height) or two words of different text lines overlapping. Two boxes overlap
    when they share more than a fifth of the smaller one's height both across and down (a
    subscript touching its letter shares less: pdftotext's boxes are the fonts' whole ascent
    and descent, so neighbours in a formula share a sliver)."""
    problems = []
    for x0, y0, x1, y1, t, _ in words:
        if x0 < -0.5 or y0 < -0.5 or x1 > box_width + 0.5 or y1 > box_height + 0.5:
            problems.append(f"{t!r} at ({x0:.1f}, {y0:.1f})-({x1:.1f}, {y1:.1f}) outside the "
                            f"figure's {box_width:.1f} x {box_height:.1f} pt")
    for i, a in enumerate(words):
        for b in words[:i]:
            if a[5] == b[5]:
                continue
            tol = 0.2 * min(a[3] - a[1], b[3] - b[1])
            dx = min(a[2], b[2]) - max(a[0], b[0])
            dy = min(a[3], b[3]) - max(a[1], b[1])
            if dx > tol and dy > tol:
                problems.append(f"{a[4]!r} and {b[4]!r} overlap by {dx:.1f} x {dy:.1f} pt")
    return problems


@case
def latex_figures_fit_the_page():
    """Every preset's --latex figure in a document at \\linewidth and at 0.5\\linewidth: it
    compiles; from pdftotext -bbox-layout, every word lies inside the figure's box, no two words
    of different lines overlap, and the text holds no '?' that the SVG's text does not."""
    with tempfile.TemporaryDirectory() as d:
        figures = ""
        for name in PRESETS:
            expect_ok("render", name, "-o", os.path.join(d, f"{name}.pdf"), "--latex", "-q")
            expect_ok("render", name, "-o", os.path.join(d, f"{name}.svg"), "-q")
            for width in ("\\linewidth", "0.5\\linewidth"):
                figures += (f"\\def\\svgwidth{{{width}}}\\input{{{name}.pdf_tex}}\\newpage\n")
        doc = os.path.join(d, "doc.tex")
        # One figure a page, at the page's top-left corner; the page as wide as \linewidth.
        with open(doc, "w") as f:
            f.write("\\documentclass{article}\n\\usepackage{graphicx}\n\\usepackage{color}\n"
                    "\\usepackage[paperwidth=345pt,paperheight=400pt,margin=0pt]{geometry}\n"
                    "\\pagestyle{empty}\\parindent=0pt\\topskip=0pt\n\\begin{document}\n"
                    + figures + "\\end{document}\n")
        p = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", doc],
                           cwd=d, capture_output=True, text=True, errors="replace", timeout=300)
        check(p.returncode == 0, "pdflatex failed:\n" + p.stdout[-2000:])
        pages = layout_words(os.path.join(d, "doc.pdf"))
        check(len(pages) == 2 * len(PRESETS), f"{len(pages)} pages for {len(PRESETS)} presets")
        failures = []
        for k, name in enumerate(PRESETS):
            svg = open(os.path.join(d, f"{name}.svg"), encoding="utf-8").read()
            svg_text = "".join(re.findall(r"<text [^>]*>([^<]*)</text>", svg))
            for j, scale in enumerate((1.0, 0.5)):
                _, _, words = pages[2 * k + j]
                box_width = 345 * scale
                box_height = box_width * H / W
                where = f"{name} at {scale:g}\\linewidth"
                failures += [f"{where}: {m}" for m in latex_fit_failures(words, box_width,
                                                                         box_height)]
                marks = sum(t.count("?") for *_, t, _ in words)
                if marks > svg_text.count("?"):
                    failures.append(f"{where}: {marks} '?' against the SVG's "
                                    f"{svg_text.count('?')}: "
                                    + " ".join(t for *_, t, _ in words if "?" in t))
            print(f"{name}: {len(pages[2 * k][2])} words")
        check(not failures, "\n".join(failures[:40]))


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
