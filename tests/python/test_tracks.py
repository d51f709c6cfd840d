"""Rotation tracks from NumPy arrays and scipy Rotations (issue 26): rotviz.track reads them as a
recorded log is read, a Figure draws them as `rotviz render ... --data` draws a log, and what it
saves replays without them."""
import os
import subprocess
import warnings

import numpy as np
import pytest

import rotviz

ROTVIZ = os.environ["ROTVIZ"]
SOURCE = os.environ["ROTVIZ_SOURCE"]
LOG = os.path.join(SOURCE, "examples", "tum-fr1-xyz-first200.txt")
SIZE = (320, 180)


def tum_columns():
    """The TUM log's times and scalar-last quaternions, read by NumPy (not by rotviz)."""
    rows = np.loadtxt(LOG, comments="#")
    return rows[:, 0], rows[:, 4:8]


def test_a_track_of_the_logs_rows_draws_what_render_data_draws(tmp_path):
    times, xyzw = tum_columns()
    track = rotviz.track(times, xyzw, kind="quat", scalar_first=False, name="tum")
    assert len(track) == len(times) and track.t0 == pytest.approx(times[0])
    out = tmp_path / "cli.png"
    subprocess.run([ROTVIZ, "render", "trajectory", "--data", LOG, "--size",
                    f"{SIZE[0]}x{SIZE[1]}", "-o", str(out), "-q"], check=True)
    cli = rotviz.load_png(str(out))
    for data in (track, LOG):
        image = rotviz.Figure("trajectory", data=data, size=SIZE).render()
        assert rotviz.diff(image, cli)["identical"], data


def test_every_kind_of_rotation_gives_the_same_track():
    times, xyzw = tum_columns()
    times, xyzw = times[:40], xyzw[:40]
    wxyz = xyzw[:, [3, 0, 1, 2]]
    want = rotviz.track(times, wxyz, kind="quat")
    kinds = {
        "matrix": rotviz.convert(wxyz, from_="quat", to="matrix"),
        "rotvec": rotviz.convert(wxyz, from_="quat", to="rotvec"),
        "euler:ZYX": rotviz.convert(wxyz, from_="quat", to="euler:ZYX"),
    }
    tracks = [rotviz.track(times, xyzw, kind="quat", scalar_first=False),
              rotviz.track(times, -wxyz, kind="quat"),  # q and -q are one rotation
              rotviz.track(times, kinds["matrix"]),  # told by the shape
              rotviz.track(times, kinds["rotvec"]),
              rotviz.track(times, kinds["euler:ZYX"], kind="euler:ZYX")]
    for t in tracks:
        np.testing.assert_allclose(np.abs(np.sum(t.quats * want.quats, axis=1)), 1, atol=1e-12)
        np.testing.assert_array_equal(t.times, want.times)
    # Signs are made continuous, so neighbouring samples are never a q / -q jump.
    flipped = wxyz.copy()
    flipped[1::2] *= -1
    q = rotviz.track(times, flipped, kind="quat").quats
    assert (np.sum(q[1:] * q[:-1], axis=1) >= 0).all()


def test_a_scipy_rotation_is_read_through_its_public_api():
    transform = pytest.importorskip("scipy.spatial.transform")
    times = np.linspace(0, 2, 21)
    spin = transform.Rotation.from_rotvec(np.outer(times, [0.2, 0.9, 0.1]))
    track = rotviz.track(times, spin)
    np.testing.assert_allclose(np.abs(np.sum(track.quats * rotviz.convert(spin, to="quat"), axis=1)),
                               1, atol=1e-12)
    with pytest.raises(rotviz.InputError, match="tells its own kind"):
        rotviz.track(times, spin, kind="quat")


def test_a_dict_scene_reads_its_arrays_by_name():
    times = np.linspace(0, 1, 11)
    scene = {"name": "mine",
             "timeline": {"duration": "data", "tracks": [
                 {"rotation": "R", "data": {"array": "imu"}}]},
             "elements": [{"type": "frame", "rotation": {"track": "R"}}]}
    spin = rotviz.track(times, np.outer(times, [0, 0, np.pi / 2]))
    still = rotviz.track(times, np.zeros((11, 3)))
    fig = rotviz.Figure(scene, tracks={"imu": spin}, size=SIZE)
    assert fig.frames == 31  # one second at 30 fps, both ends
    first, last = (rotviz.Figure(scene, tracks={"imu": spin}, size=SIZE, frame=f).render()
                   for f in (0, 30))
    assert not rotviz.diff(first, last)["identical"]  # a quarter turn about z
    np.testing.assert_array_equal(first, rotviz.Figure(scene, tracks={"imu": still}, size=SIZE,
                                                       frame=30).render())
    with pytest.raises(rotviz.SceneError, match=r"data.array: no array 'imu' \(did you mean imx"):
        rotviz.Figure(scene, tracks={"imx": spin})
    with pytest.raises(rotviz.SceneError, match=r"no array 'imu'; arrays are given by .*tracks="):
        rotviz.Figure(scene)
    scene["timeline"]["tracks"][0]["data"] = {"file": "log.txt"}
    with pytest.raises(rotviz.SceneError, match="a scene given as a dict has no folder"):
        rotviz.Figure(scene)
    with pytest.raises(TypeError, match=r"tracks\['imu'\]: give a rotviz.Track"):
        rotviz.Figure(scene, tracks={"imu": np.zeros((3, 4))})


def test_a_bad_array_is_refused_naming_its_sample():
    times = np.linspace(0, 1, 5)
    quats = np.tile([1.0, 0, 0, 0], (5, 1))
    with pytest.raises(rotviz.InputError, match=r"an \(N, 4\) array is quaternions in an order "
                                                r"to name: kind=\"quat\""):
        rotviz.track(times, quats)
    with pytest.raises(rotviz.InputError, match=r"5 rotations need 5 times"):
        rotviz.track(times[:4], quats, kind="quat")
    bad = quats.copy()
    bad[3] = [2, 0, 0, 0]
    with pytest.raises(rotviz.SceneError, match=r"^imu, index 3: the quaternion .* has norm 2"):
        rotviz.track(times, bad, kind="quat", name="imu")
    bad[3] = [np.nan, 0, 0, 0]
    with pytest.raises(rotviz.SceneError, match=r"^track, index 3: a rotation value is NaN"):
        rotviz.track(times, bad, kind="quat")
    with pytest.raises(rotviz.SceneError, match=r"^track, index 2: time goes backwards"):
        rotviz.track(times[[0, 1, 0, 3, 4]], quats, kind="quat")
    with pytest.raises(rotviz.SceneError, match=r"index 1: the matrix is not a rotation"):
        rotviz.track(times[:2], np.array([np.eye(3), np.diag([1.0, 1, -1])]))
    with pytest.raises(rotviz.SceneError, match="holds no sample"):
        rotviz.track([], np.zeros((0, 3)))
    repeated = times[[0, 1, 1, 3, 4]]
    with pytest.raises(rotviz.SceneError, match="strict: a repeated time is an error"):
        rotviz.track(repeated, quats, kind="quat", strict=True)
    track = rotviz.track(repeated, quats, kind="quat", name="imu")
    assert len(track) == 4 and len(track.warnings) == 1
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rotviz.Figure("trajectory", data=track, size=SIZE)
    assert [str(w.message) for w in caught] == track.warnings
    assert "index 2 repeats index 1's" in track.warnings[0]


def test_data_replaces_only_where_there_are_data_tracks():
    track = rotviz.track([0, 1], np.zeros((2, 3)))
    with pytest.raises(rotviz.UsageError, match="rotating-frame has none"):
        rotviz.Figure("rotating-frame", data=track)


def test_a_figure_of_arrays_saves_a_png_that_replays_without_them(tmp_path):
    times = np.linspace(0, 2, 9)
    track = rotviz.track(times, np.outer(times, [0.4, -0.7, 0.3]))
    fig = rotviz.Figure("trajectory", data=track, size=SIZE, time=1.5)
    fig.save(str(tmp_path / "a.png"))
    subprocess.run([ROTVIZ, "render", "--from-png", str(tmp_path / "a.png"), "-o",
                    str(tmp_path / "b.png"), "-q"], check=True)
    again = rotviz.load_png(str(tmp_path / "b.png"))
    np.testing.assert_array_equal(again, fig.render())
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_time_and_t_pick_the_nearest_frame():
    fig = rotviz.Figure("rotating-frame", size=SIZE)
    fps = 30  # rotating-frame's timeline
    assert rotviz.Figure("rotating-frame", time=1.0).frame == fps
    assert rotviz.Figure("rotating-frame", time=1.01).frame == fps
    assert rotviz.Figure("rotating-frame", t=0).frame == 0
    assert rotviz.Figure("rotating-frame", t=1).frame == fig.frames - 1
    np.testing.assert_array_equal(rotviz.Figure("rotating-frame", size=SIZE, time=0.5).render(),
                                  rotviz.Figure("rotating-frame", size=SIZE, frame=15).render())
    with pytest.raises(rotviz.UsageError, match=r"time = 1000 s is outside 0\.\."):
        rotviz.Figure("rotating-frame", time=1000)
    with pytest.raises(rotviz.UsageError, match=r"t = -0.5 is outside 0\.\.1"):
        rotviz.Figure("rotating-frame", t=-0.5)
    with pytest.raises(rotviz.UsageError, match="one of frame=, time="):
        rotviz.Figure("rotating-frame", frame=1, time=0.1)


def test_a_scene_file_reads_the_logs_beside_it_and_nothing_else(tmp_path):
    scene = {"name": "beside",
             "timeline": {"duration": "data", "tracks": [
                 {"rotation": "R", "data": {"file": "log.txt", "format": "tum"}}]},
             "elements": [{"type": "frame", "rotation": {"track": "R"}}]}
    folder = tmp_path / "figure"
    folder.mkdir()
    (folder / "log.txt").write_bytes(open(LOG, "rb").read())
    import json
    (folder / "scene.json").write_text(json.dumps(scene))
    fig = rotviz.Figure(str(folder / "scene.json"), size=SIZE)
    assert fig.frames > 1
    (tmp_path / "outside.txt").write_bytes(open(LOG, "rb").read())
    scene["timeline"]["tracks"][0]["data"]["file"] = "../outside.txt"
    (folder / "scene.json").write_text(json.dumps(scene))
    with pytest.raises(rotviz.SceneError, match="a scene reads only the files beside or below it"):
        rotviz.Figure(str(folder / "scene.json"))
