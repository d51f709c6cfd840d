"""rotviz in Jupyter without a browser (issue 27, item 1): the PNG a figure shows inline, SVG
only when asked for, an animation as an HTML5 <video> with the MP4 embedded and a still
fallback, rotviz.show, and the sliders of rotviz.interact driven from Python: each change
renders the figure at the new values, the image's bytes are that render's."""
import base64
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import rotviz
from rotviz import notebook

SIZE = (320, 180)


def decode_png(tmp_path, data, name="decoded.png"):
    path = tmp_path / name
    path.write_bytes(data)
    return rotviz.load_png(str(path))


def test_a_figure_shows_as_its_png(tmp_path):
    fig = rotviz.Figure("euler-gimbal", size=SIZE, first=0.4)
    data = fig._repr_png_()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    np.testing.assert_array_equal(decode_png(tmp_path, data), fig.render())
    # Recorded as save() records it: --from-png makes the same pixels again.
    (tmp_path / "shown.png").write_bytes(data)
    subprocess.run([os.environ["ROTVIZ"], "render", "--from-png", str(tmp_path / "shown.png"),
                    "-o", str(tmp_path / "again.png"), "-q"], check=True, capture_output=True)
    np.testing.assert_array_equal(rotviz.load_png(str(tmp_path / "again.png")), fig.render())


def test_svg_only_when_asked_for(tmp_path):
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    assert not hasattr(fig, "_repr_svg_")  # a figure shows as PNG; SVG is opt-in
    vector = fig.svg()
    fig.save(str(tmp_path / "saved.svg"))
    assert vector.data == (tmp_path / "saved.svg").read_bytes()
    # Shown from the <svg> element on (no XML declaration, which HTML exports refuse).
    text = vector.data.decode("utf-8")
    assert text.startswith("<?xml") and vector._repr_svg_() == text[text.index("<svg"):]
    # And as an <img> with the SVG as a data URL, which HTML exports keep.
    image = re.fullmatch(f'<img width="{SIZE[0]}" height="{SIZE[1]}" alt="[^"]*" '
                         r'src="data:image/svg\+xml;base64,([^"]+)">', vector._repr_html_())
    assert image and base64.b64decode(image.group(1)) == vector.data
    vector.save(str(tmp_path / "again.svg"))
    assert (tmp_path / "again.svg").read_bytes() == vector.data


def ffprobe(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                          "-show_entries", "stream=codec_name,pix_fmt,width,height,nb_read_frames",
                          "-of", "json", str(path)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)["streams"][0]


def test_an_animation_is_an_inline_video_with_a_still_fallback(tmp_path):
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    clip = fig.video(frames=(0, 6))
    page = clip._repr_html_()
    assert page.startswith("<video ") and page.endswith("</video>")
    assert re.search(r"<video [^>]*\bloop\b", page) and "controls" in page
    source = re.search(r'<source type="video/mp4" src="data:video/mp4;base64,([^"]+)">', page)
    assert source and base64.b64decode(source.group(1)) == clip.data
    (tmp_path / "clip.mp4").write_bytes(clip.data)
    stream = ffprobe(tmp_path / "clip.mp4")
    assert stream == {"codec_name": "h264", "pix_fmt": "yuv420p", "width": SIZE[0],
                      "height": SIZE[1], "nb_read_frames": "6"}
    # The poster and the <img> inside <video> are the figure's still, as is _repr_png_.
    stills = re.findall(r'(?:poster|src)="data:image/png;base64,([^"]+)"', page)
    assert len(stills) == 2 and stills[0] == stills[1]
    assert base64.b64decode(stills[0]) == clip._repr_png_() == clip.still
    np.testing.assert_array_equal(decode_png(tmp_path, clip.still), fig.render())
    clip.save(str(tmp_path / "saved.mp4"))
    assert (tmp_path / "saved.mp4").read_bytes() == clip.data


def test_video_refusals(monkeypatch):
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    with pytest.raises(ValueError, match="format='gif' is not one of mp4, webm"):
        fig.video(frames=(0, 2), format="gif")
    with pytest.raises(ValueError, match="frames="):
        fig.video(frames=(5, 5))
    monkeypatch.setattr(notebook, "EMBED_LIMIT", 1000)
    with pytest.raises(rotviz.UsageError, match="beyond the 0 MiB a notebook embeds"):
        fig.video(frames=(0, 3))


def test_webm_on_request():
    clip = rotviz.Figure("rotating-frame", size=SIZE).video(frames=(0, 2), format="webm")
    assert clip.data[:4] == b"\x1a\x45\xdf\xa3"  # Matroska/WebM
    assert 'type="video/webm" src="data:video/webm;base64,' in clip._repr_html_()


def test_show_displays_in_ipython(monkeypatch):
    shown = []
    monkeypatch.setattr(notebook, "_ipython_display", lambda: shown.append)
    assert rotviz.show("euler-gimbal", first=0.2) is None
    assert rotviz.show("rotating-frame", vector=True) is None
    assert rotviz.show("rotating-frame", video=True, frames=(0, 2), size=SIZE) is None
    given = rotviz.Figure("euler-gimbal", size=SIZE)
    assert rotviz.show(given) is None and rotviz.show(given, first=0.2) is None
    figure, vector, clip, same, changed = shown
    assert same is given and changed.size == SIZE
    assert changed.parameters()["first"] == figure.parameters()["first"]
    assert isinstance(figure, rotviz.Figure) and figure.size == (640, 360)
    assert figure.parameters()["first"] == rotviz.Figure("euler-gimbal", first=0.2).parameters()[
        "first"]
    assert isinstance(vector, notebook.SVG) and isinstance(clip, notebook.Video)


def test_show_outside_ipython_writes_the_file(tmp_path):
    out = subprocess.run([sys.executable, "-c", "import rotviz; rotviz.show('rotating-frame', "
                          "size=(320, 180))"], capture_output=True, text=True, check=True).stdout
    match = re.fullmatch(
        r"rotviz.show: not in IPython, so the figure was written to (\S+/figure\.png)\n", out)
    assert match, out
    np.testing.assert_array_equal(rotviz.load_png(match.group(1)),
                                  rotviz.Figure("rotating-frame", size=SIZE).render())


def test_changed_and_describe(tmp_path):
    fig = rotviz.Figure("euler-gimbal", size=SIZE, frame=5, first=0.2)
    values = {p["name"]: p["value"] for p in fig.describe()["parameters"]}
    assert values["first"] == 0.2 and values["sequence"] == "ZYZ"
    moved = fig.changed(first=0.5)
    assert moved.frame == 5 and fig.parameters()["first"] != moved.parameters()["first"]
    assert fig.changed(frame=None).frame == rotviz.Figure("euler-gimbal").frame  # the still
    np.testing.assert_array_equal(
        moved.render(), rotviz.Figure("euler-gimbal", size=SIZE, frame=5, first=0.5).render())
    # The record replays the last value of a parameter set twice.
    moved.save(str(tmp_path / "moved.png"))
    subprocess.run([os.environ["ROTVIZ"], "render", "--from-png", str(tmp_path / "moved.png"),
                    "-o", str(tmp_path / "again.png"), "-q"], check=True, capture_output=True)
    np.testing.assert_array_equal(rotviz.load_png(str(tmp_path / "again.png")), moved.render())
    with pytest.raises(TypeError, match="unknown parameter 'frist'"):
        fig.changed(frist=1)
    with pytest.raises(rotviz.UsageError, match="frame"):
        fig.changed(frame=10 ** 6)


@pytest.fixture(params=["ipywidgets", "stand-ins"])
def widgets(request, monkeypatch):
    """Each slider test twice: with ipywidgets, and with the stand-ins that rotviz.interact uses
    where there are no widgets (ROTVIZ_WIDGETS=0), which take values from code all the same."""
    if request.param == "ipywidgets":
        pytest.importorskip("ipywidgets")
    else:
        monkeypatch.setenv("ROTVIZ_WIDGETS", "0")
    return request.param


def test_sliders_render_the_figure_at_their_values(tmp_path, widgets):
    panel = rotviz.interact("euler-gimbal", size=SIZE)
    names = [p["name"] for p in rotviz.describe("euler-gimbal")["parameters"]
             if "." not in p["name"] and p["name"] not in ("labels", "title", "readout")]
    assert list(panel.controls) == names + ["frame"]
    still = rotviz.Figure("euler-gimbal", size=SIZE)
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), still.render())
    distance = panel.controls["distance"]  # an angle: the slider is in degrees
    spec = next(p for p in rotviz.describe("euler-gimbal")["parameters"] if p["name"] == "distance")
    assert (distance.min, distance.max) == (np.degrees(spec["min"]), np.degrees(spec["max"]))
    assert distance.value == pytest.approx(np.degrees(spec["default"]))

    before = panel.image.value
    distance.value = 12.5
    assert panel.image.value != before and panel.message.value == ""
    direct = rotviz.Figure("euler-gimbal", size=SIZE, distance=np.radians(12.5))
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())

    panel.controls["frame"].value = 7
    panel.controls["sequence"].value = "ZXZ"
    panel.controls["highlight"].value = False
    direct = rotviz.Figure("euler-gimbal", size=SIZE, frame=7, distance=np.radians(12.5),
                           sequence="ZXZ", highlight=False)
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())
    assert panel.figure.frame == 7

    # Fewer frames: the frame slider's range follows, its value clamped, one render.
    panel.controls["frames"].value = 5
    assert panel.controls["frame"].max == 4 and panel.figure.frame == 4
    direct = rotviz.Figure("euler-gimbal", size=SIZE, frame=4, frames=5, distance=np.radians(12.5),
                           sequence="ZXZ", highlight=False)
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())


def test_a_refused_value_keeps_the_image_and_says_why(tmp_path, widgets):
    panel = rotviz.interact("rotating-frame", size=SIZE, controls=["axis"])
    assert list(panel.controls) == ["axis", "frame"]
    x, y, z = panel.controls["axis"].children
    x.value = y.value = 0.0  # the axis (0, 0, 1), then (0, 0, 0):
    before = panel.image.value
    z.value = 0.0
    assert panel.image.value == before
    assert "axis direction is zero" in panel.message.value
    x.value = 1.0  # a valid axis again: rendered, message gone
    assert panel.message.value == ""
    direct = rotviz.Figure("rotating-frame", size=SIZE, axis=(1, 0, 0))
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())
    with pytest.raises(TypeError, match="no parameter 'axes' in rotating-frame"):
        rotviz.interact("rotating-frame", controls=["axes"])


def test_interact_on_a_figure_keeps_its_values(tmp_path, widgets):
    fig = rotviz.Figure("euler-gimbal", size=SIZE, frame=3, sequence="ZYX")
    panel = rotviz.interact(fig, controls=["distance", "camera.azimuth"])
    assert panel.controls["frame"].value == 3
    panel.controls["camera.azimuth"].value = 90.0
    direct = rotviz.Figure("euler-gimbal", size=SIZE, frame=3, sequence="ZYX",
                           **{"camera.azimuth": np.pi / 2})
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())


def test_a_panel_shows_its_widgets_or_else_its_figure(widgets, monkeypatch):
    display = pytest.importorskip("IPython.display")
    shown = []
    monkeypatch.setattr(display, "display", shown.append)
    panel = rotviz.interact("euler-gimbal", size=SIZE, controls=["distance"])
    panel._ipython_display_()
    if widgets == "ipywidgets":
        assert panel.without is None and shown == [panel.widget]
        assert panel.image in panel.widget.children
    else:
        assert panel.without == "ROTVIZ_WIDGETS=0" and shown == [panel.figure]


def test_without_ipywidgets_a_still_and_one_line():
    script = ("import sys; sys.modules['ipywidgets'] = None\n"
              "import rotviz\n"
              "panel = rotviz.interact('euler-gimbal', size=(320, 180))\n"
              "panel.controls['distance'].value = 10.0\n"
              "print(panel.figure.parameters()['distance'])\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    assert out == ["rotviz.interact: ipywidgets is not installed (Debian: python3-ipywidgets), "
                   "so this is the still figure without sliders (its controls take values from "
                   "code)",
                   rotviz.Figure("euler-gimbal", distance="10*deg").parameters()["distance"]]


def test_sliders_over_a_figure_of_numpy_rotations(tmp_path, widgets):
    # A figure made from arrays (data=): its copies at new values keep the track.
    times = np.linspace(0.0, 1.0, 11)
    rotations = np.array([rotviz.exp([0.0, 0.0, 2.0 * t]) for t in times])
    fig = rotviz.Figure("trajectory", size=SIZE, data=rotviz.track(times, rotations))
    panel = rotviz.interact(fig, controls=["sequence"])
    panel.controls["frame"].value = 12
    panel.controls["sequence"].value = "ZYZ"
    direct = rotviz.Figure("trajectory", size=SIZE, data=rotviz.track(times, rotations), frame=12,
                           sequence="ZYZ")
    np.testing.assert_array_equal(decode_png(tmp_path, panel.image.value), direct.render())
