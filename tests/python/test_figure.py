"""rotviz.Figure: in-process figures with the pixels and files of `rotviz render`, parameters
checked as --set checks them, one GL context shared by threads, a forked child with its own
(issue 26, items 1-2)."""
import hashlib
import multiprocessing
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import rotviz

ROTVIZ = os.environ["ROTVIZ"]
SIZE = (320, 180)


def cli_render(tmp_path, name, out, *args):
    path = str(tmp_path / out)
    subprocess.run([ROTVIZ, "render", name, "--size", f"{SIZE[0]}x{SIZE[1]}", "-o", path, "-q",
                    *args], check=True, capture_output=True)
    return path


def test_render_gives_the_pixels_of_rotviz_render(tmp_path):
    fig = rotviz.Figure("euler-gimbal", size=SIZE, first=0.3, sequence="ZYX")
    image = fig.render()
    assert image.shape == (SIZE[1], SIZE[0], 4) and image.dtype == np.uint8
    assert not image.flags.owndata  # the renderer's buffer, handed over without a copy
    cli = rotviz.load_png(cli_render(tmp_path, "euler-gimbal", "a.png", "--set", "first=0.3",
                                     "--set", "sequence=ZYX"))
    np.testing.assert_array_equal(image, cli)
    fig.save(str(tmp_path / "b.png"))
    np.testing.assert_array_equal(rotviz.load_png(str(tmp_path / "b.png")), cli)
    # The saved PNG is recorded: --from-png makes the same pixels again.
    subprocess.run([ROTVIZ, "render", "--from-png", str(tmp_path / "b.png"), "-o",
                    str(tmp_path / "c.png"), "-q"], check=True, capture_output=True)
    np.testing.assert_array_equal(rotviz.load_png(str(tmp_path / "c.png")), cli)


def test_vector_files_are_the_bytes_of_rotviz_render(tmp_path):
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    for ext in ("svg", "pdf"):
        fig.save(str(tmp_path / f"py.{ext}"))
        cli = cli_render(tmp_path, "rotating-frame", f"cli.{ext}")
        with open(tmp_path / f"py.{ext}", "rb") as a, open(cli, "rb") as b:
            assert a.read() == b.read(), ext
    fig.save(str(tmp_path / "tex.pdf"), latex=True)
    assert (tmp_path / "tex.pdf_tex").read_text().count("\\put") > 0
    with pytest.raises(ValueError, match=r"\.png, \.svg or \.pdf"):
        fig.save(str(tmp_path / "x.jpg"))


def test_parameters_are_checked_as_set_checks_them():
    with pytest.raises(TypeError, match=r"unknown parameter 'frist'.*did you mean first"):
        rotviz.Figure("euler-gimbal", frist=0.3)
    with pytest.raises(rotviz.SceneError, match="sequence"):
        rotviz.Figure("euler-gimbal", sequence="QQQ")
    with pytest.raises(rotviz.SceneError, match=r"parameter 'first' \(angle\): give a number"):
        rotviz.Figure("euler-gimbal", first=[1, 2])
    with pytest.raises(rotviz.SceneError, match=r"expression 'not a number \+'.*unexpected"):
        rotviz.Figure("euler-gimbal", first="not a number +")
    degrees = rotviz.Figure("euler-gimbal", first="30*deg").parameters()["first"]
    radians = rotviz.Figure("euler-gimbal", first=np.pi / 6).parameters()["first"]
    assert degrees == radians
    with pytest.raises(rotviz.UsageError, match="frame"):
        rotviz.Figure("rotating-frame", frame=10 ** 6)
    assert issubclass(rotviz.UsageError, ValueError) and issubclass(rotviz.UsageError, rotviz.Error)
    with pytest.raises(rotviz.SceneError, match="no-such-scene"):
        rotviz.Figure("no-such-scene")


def test_a_scene_as_a_dict():
    scene = {"name": "mine", "elements": [{"type": "frame", "rotation": {"axis_angle": {
        "axis": [0, 0, 1], "angle": 0.5}}}]}
    fig = rotviz.Figure(scene, size=SIZE)
    image = fig.render()
    assert fig.name == "mine" and image[..., 3].max() == 255
    assert (image[..., :3] < 200).any()  # something is drawn


def test_animate_writes_frames_and_videos(tmp_path):
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    calls = []
    n = fig.animate(str(tmp_path / "seq"), frames=(0, 3), progress=lambda: calls.append(1))
    assert n == 3 and len(calls) == 3
    assert sorted(os.listdir(tmp_path / "seq")) == [f"frame_{k:05d}.png" for k in range(3)]
    first = rotviz.load_png(str(tmp_path / "seq" / "frame_00000.png"))
    np.testing.assert_array_equal(first, rotviz.Figure("rotating-frame", size=SIZE, frame=0)
                                  .render())
    assert fig.animate(str(tmp_path / "a.gif"), frames=(0, 4)) == 4
    assert (tmp_path / "a.gif").read_bytes()[:6] == b"GIF89a"
    with pytest.raises(ValueError, match="frames="):
        fig.animate(str(tmp_path / "b.gif"), frames=(3, 3))


def digest(name, frame):
    return hashlib.sha256(rotviz.Figure(name, size=SIZE, frame=frame).render().tobytes()).hexdigest()


def test_threads_take_turns_on_one_context():
    want = {f: digest("rotating-frame", f) for f in range(4)}
    got = {}

    def work(f):
        got[f] = digest("rotating-frame", f)

    threads = [threading.Thread(target=work, args=(f,)) for f in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert got == want


def child_digest(name, frame):
    """digest() in a child forked now; its answer, or the RenderError it raised, as text."""
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(1) as pool:
        try:
            return pool.apply(digest, (name, frame))
        except rotviz.RenderError as e:
            return f"RenderError: {e}"


def test_a_child_forked_before_the_first_figure_renders_and_one_forked_after_is_told():
    # Run in a fresh interpreter, so that "before the first figure" holds.
    script = (
        "import sys; sys.path[:0] = " + repr([os.path.dirname(__file__)]) + "\n"
        "import test_figure as t\n"
        "before = t.child_digest('rotating-frame', 2)\n"
        "want = t.digest('rotating-frame', 2)\n"
        "after = t.child_digest('rotating-frame', 2)\n"
        "print(before == want)\n"
        "print(after)\n"
        "print(t.digest('rotating-frame', 2) == want)\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120, check=True).stdout.splitlines()
    assert out[0] == "True", out
    assert out[1].startswith("RenderError: this process was forked after rotviz rendered"), out
    assert "spawn" in out[1] and out[2] == "True", out


def test_spawned_workers_render_the_same_figure():
    ctx = multiprocessing.get_context("spawn")
    want = digest("rotating-frame", 2)
    with ctx.Pool(1) as pool:
        assert pool.apply(digest, ("rotating-frame", 2)) == want


def test_scene_errors_carry_their_place(tmp_path):
    """rotviz.SceneError names the file, line, column and JSON path of the value at fault, as
    `rotviz render` places it, for errors found reading the scene and drawing it."""
    lines = ['{', '  "name": "bad",', '  "elements": [',
             '    {"type": "frame", "rotation": {"axis_angle": {"axis": [0, 0, 1], '
             '"angle": "alpah * 2"}}}', '  ]', '}']
    path = tmp_path / "bad.json"
    path.write_text("\n".join(lines) + "\n")
    column = lines[3].index("alpah") + 1
    with pytest.raises(rotviz.SceneError) as caught:
        rotviz.Figure(str(path), size=SIZE).render()
    e = caught.value
    assert (e.file, e.path, e.line, e.column) == (
        str(path), ".elements[0].rotation.axis_angle.angle", 4, column)
    assert str(e).startswith(f"{path}.elements[0].rotation.axis_angle.angle (line 4, column "
                             f"{column}): expression 'alpah * 2'")
    cli = subprocess.run([ROTVIZ, "render", str(path), "-o", str(tmp_path / "x.png")],
                         capture_output=True, text=True)
    assert cli.returncode != 0 and f"(line 4, column {column})" in cli.stderr
    lines[3] = '    {"type": "frame", "colr": "red"}'
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(rotviz.SceneError, match=r"\(line 4, column 31\): unknown key 'colr'") as c:
        rotviz.Figure(str(path))
    assert (c.value.path, c.value.line) == (".elements[0].colr", 4)
    with pytest.raises(rotviz.SceneError) as c:
        rotviz.Figure({"name": "d", "elements": [{"type": "frame", "colr": 1}]})
    assert (c.value.file, c.value.path, c.value.line) == (None, ".elements[0].colr", None)
    with pytest.raises(rotviz.SceneError) as c:
        rotviz.Figure("no-such-preset")
    assert (c.value.file, c.value.path, c.value.line, c.value.column) == (None,) * 4


def resident_mb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 1e6


def test_rendering_again_and_again_holds_its_memory():
    """A figure rendered 40 times keeps the process's memory flat: each render used to leave a
    1280x720 allocation behind in OSMesa (3.7 MB a render, 150 MB over these 40), from making the
    context current on a 1x1 framebuffer before every render."""
    fig = rotviz.Figure("rotating-frame", size=(1280, 720))
    for _ in range(5):
        fig.render()
    before = resident_mb()
    for _ in range(40):
        fig.render()
    assert resident_mb() - before < 20


def test_figures_one_after_another_are_the_pixels_of_fresh_processes(tmp_path):
    """One process renders figures in turn (other frames, other scenes, other sizes, the same
    figure again), each drawn over what the last one left in the renderer: every image is the
    one `rotviz render` makes in a process of its own. (The same figure again without text came
    out blank once the context was no longer rebound before each render.)"""
    bare = {"labels": False, "title": False}  # nothing but geometry: no text drawn each time
    sequence = [("rotating-frame", 36, SIZE, {}), ("rotating-frame", 37, SIZE, {}),
                ("rotating-frame", 36, SIZE, {}), ("euler-gimbal", 20, SIZE, {}),
                ("rotating-frame", 80, (400, 240), {}), ("rotating-frame", 80, (400, 240), {}),
                ("rotating-frame", 36, SIZE, bare), ("rotating-frame", 36, SIZE, bare),
                ("rotating-frame", 36, SIZE, bare), ("rotating-frame", 81, SIZE, bare)]
    for k, (name, frame, size, params) in enumerate(sequence):
        fig = rotviz.Figure(name, size=size, frame=frame, **params)
        if k % 2:  # through save(), whose image is freed before the next render
            fig.save(str(tmp_path / f"{k}-saved.png"))
            image = rotviz.load_png(str(tmp_path / f"{k}-saved.png"))
        else:
            image = fig.render()
        out = str(tmp_path / f"{k}.png")
        sets = [a for n, v in params.items() for a in ("--set", f"{n}={str(v).lower()}")]
        subprocess.run([ROTVIZ, "render", name, "--frame", str(frame), "--size",
                        f"{size[0]}x{size[1]}", *sets, "-o", out, "-q"], check=True)
        np.testing.assert_array_equal(image, rotviz.load_png(out), err_msg=f"{k}: {name} {frame}")


def test_a_save_that_fails_leaves_the_next_one_whole(tmp_path):
    """save() draws into an image it keeps for the next save; a figure that fails to evaluate
    (an axis of length zero) must not leave that image half given away."""
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    fig.save(str(tmp_path / "a.png"))
    with pytest.raises(rotviz.SceneError, match="axis direction is zero"):
        rotviz.Figure("rotating-frame", size=SIZE, axis=(0, 0, 0)).save(str(tmp_path / "b.png"))
    assert not (tmp_path / "b.png").exists()
    fig.save(str(tmp_path / "c.png"))
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "c.png").read_bytes()
