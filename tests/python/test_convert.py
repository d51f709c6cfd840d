"""rotviz.convert on NumPy arrays: the numbers of `rotviz convert`, every kind, shapes, dtypes and
memory orders, scipy Rotation input, errors as rotviz exceptions (issue 26)."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import rotviz

ROTVIZ = os.environ["ROTVIZ"]
SEQUENCES = ["ZYZ", "XYZ", "zyx", "xyx"]
KINDS = ["matrix", "quat", "rotvec", "axis-angle"] + [f"euler:{s}" for s in SEQUENCES]


def random_quats(n, seed=7):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def cli_convert(quats, kinds):
    """The command line's answer for each quaternion, as parsed JSON objects."""
    lines = "".join(json.dumps({"quat": list(map(float, q))}) + "\n" for q in quats)
    out = subprocess.run([ROTVIZ, "convert", "--to", ",".join(kinds)], input=lines, text=True,
                         capture_output=True, check=True).stdout
    return [json.loads(line) for line in out.splitlines()]


def test_every_kind_equals_rotviz_convert_exactly():
    quats = random_quats(50)
    # Special rotations too: the identity, angle pi, gimbal lock of ZYZ and XYZ.
    quats = np.vstack([quats, [[1, 0, 0, 0], [0, 1, 0, 0], [np.cos(0.3), 0, 0, np.sin(0.3)],
                               [np.cos(np.pi / 4), 0, np.sin(np.pi / 4), 0]]])
    got = rotviz.convert(quats, "quat", KINDS)
    want = cli_convert(quats, KINDS)
    for i, line in enumerate(want):
        np.testing.assert_array_equal(got["matrix"][i], np.array(line["matrix"]))
        np.testing.assert_array_equal(got["quat"][i], np.array(line["quat"]))
        np.testing.assert_array_equal(got["rotvec"][i], np.array(line["rotvec"]))
        axes, angles = got["axis-angle"]
        want_axis = line["axis_angle"]["axis"] or [0.0, 0.0, 0.0]
        np.testing.assert_array_equal(axes[i], np.array(want_axis))
        assert angles[i] == line["axis_angle"]["angle"]
        for s in SEQUENCES:
            np.testing.assert_array_equal(got[f"euler:{s}"][i],
                                          np.array(line["euler"][s]["angles"]))


@pytest.mark.parametrize("kind", KINDS)
def test_each_kind_reads_back_to_the_same_rotation(kind):
    quats = random_quats(200, seed=3)
    written = rotviz.convert(quats, "quat", kind)
    back = rotviz.convert(written, kind, "matrix")
    np.testing.assert_allclose(back, rotviz.convert(quats, "quat", "matrix"), atol=1e-12)


def test_scipy_rotation_in_and_scipy_order_out():
    Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    r = Rotation.from_quat(random_quats(100, seed=11))  # scipy reads [x, y, z, w]
    np.testing.assert_allclose(rotviz.convert(r, to="matrix"), r.as_matrix(), atol=1e-15)
    ours = rotviz.convert(r, to="euler:ZYZ")
    np.testing.assert_allclose(ours, r.as_euler("ZYZ"), atol=1e-9)
    xyzw = rotviz.convert(r, to="quat", scalar_first=False)
    # scipy's sign is free; ours is canonical (w >= 0): the same up to sign.
    theirs = r.as_quat()
    theirs *= np.sign(theirs[:, 3:4])
    np.testing.assert_allclose(xyzw, theirs, atol=1e-15)
    one = rotviz.convert(Rotation.from_rotvec([0.0, 0.0, 0.5]), to="rotvec")
    np.testing.assert_allclose(one, [0.0, 0.0, 0.5], atol=1e-15)


def test_scalar_last_quaternions_are_read_when_asked():
    q = random_quats(20, seed=5)
    xyzw = q[:, [1, 2, 3, 0]]
    np.testing.assert_array_equal(rotviz.convert(xyzw, "quat", "matrix", scalar_first=False),
                                  rotviz.convert(q, "quat", "matrix"))


def test_single_rotations_give_single_results():
    R = rotviz.convert(np.array([1.0, 0, 0, 0]), "quat", "matrix")
    assert R.shape == (3, 3)
    np.testing.assert_array_equal(R, np.eye(3))
    axis, angle = rotviz.convert(np.eye(3), "matrix", "axis-angle")
    assert axis.shape == (3,) and angle == 0.0
    q = rotviz.convert(([0, 0, 2.0], np.pi / 2), "axis-angle", "quat")
    np.testing.assert_allclose(q, [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], atol=1e-16)


def test_memory_order_and_dtype_do_not_matter():
    quats = random_quats(64, seed=9)
    mats = rotviz.convert(quats, "quat", "matrix")
    want = rotviz.convert(mats, "matrix", "rotvec")
    np.testing.assert_array_equal(rotviz.convert(np.asfortranarray(mats), "matrix", "rotvec"), want)
    wide = np.zeros((64, 3, 6))
    wide[:, :, ::2] = mats  # a non-contiguous view
    np.testing.assert_array_equal(rotviz.convert(wide[:, :, ::2], "matrix", "rotvec"), want)
    np.testing.assert_array_equal(rotviz.convert(mats.astype(np.float32).astype(np.float64),
                                                 "matrix", "rotvec", project=True),
                                  rotviz.convert(mats.astype(np.float32), "matrix", "rotvec",
                                                 project=True))
    ints = rotviz.convert(np.array([[0, 0, 0, 1]]), "quat", "quat")
    np.testing.assert_array_equal(ints, [[0.0, 0.0, 0.0, 1.0]])


def test_bad_rotations_raise_rotviz_errors_naming_the_row():
    q = random_quats(5)
    q[3] = 0
    with pytest.raises(rotviz.InputError, match=r"^rotation 3: quaternion \[0, 0, 0, 0\] has norm 0"):
        rotviz.convert(q, "quat", "matrix")
    q[3] = [np.nan, 0, 0, 1]
    with pytest.raises(rotviz.InputError, match=r"^rotation 3: value 0 is NaN"):
        rotviz.convert(q, "quat", "matrix")
    with pytest.raises(rotviz.InputError, match=r"not a rotation.*pass project=True"):
        rotviz.convert(2 * np.eye(3), "matrix", "quat")
    np.testing.assert_allclose(rotviz.convert(2 * np.eye(3), "matrix", "quat", project=True),
                               [1, 0, 0, 0])
    assert issubclass(rotviz.InputError, rotviz.Error)


def test_bad_shapes_and_kinds_say_what_is_allowed():
    with pytest.raises(rotviz.InputError, match=r'from_="quat" needs an array of shape \(N, 4\) or \(4,\), got \(5, 3\)'):
        rotviz.convert(np.zeros((5, 3)), "quat", "matrix")
    with pytest.raises(rotviz.InputError, match=r'unknown kind "quaternion"; valid kinds are matrix, quat'):
        rotviz.convert(np.zeros((5, 4)), "quaternion", "matrix")
    with pytest.raises(rotviz.InputError, match=r"unknown Euler sequence|ZYZ"):
        rotviz.convert(np.zeros((5, 3)), "rotvec", "euler:ZZY")
    with pytest.raises(rotviz.InputError, match=r"from_ is needed"):
        rotviz.convert(np.zeros((5, 4)))
    with pytest.raises(rotviz.InputError, match=r"pair \(axes, angles\)"):
        rotviz.convert(np.zeros((5, 4)), "axis-angle", "quat")


def test_threads_convert_side_by_side():
    quats = [random_quats(20000, seed=s) for s in range(4)]
    want = [rotviz.convert(q, "quat", "euler:ZYZ") for q in quats]
    got = [None] * 4

    def work(k):
        got[k] = rotviz.convert(quats[k], "quat", "euler:ZYZ")

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g, w in zip(got, want):
        np.testing.assert_array_equal(g, w)
