"""rotviz's rotation math (exp, log, hat, vee), its presets and describe(), and diff() by the rule
of `rotviz diff` (issue 26)."""
import os
import subprocess

import numpy as np
import pytest

import rotviz

ROTVIZ = os.environ["ROTVIZ"]


def test_exp_and_log_are_inverse_and_hat_is_the_cross_product():
    rng = np.random.default_rng(1)
    for w in rng.normal(size=(50, 3)):
        w *= 3.0 / max(np.linalg.norm(w), 3.0)  # |w| <= 3 < pi: log gives w back
        R = rotviz.exp(w)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(rotviz.log(R), w, atol=1e-12)
        p = rng.normal(size=3)
        np.testing.assert_allclose(rotviz.hat(w) @ p, np.cross(w, p), atol=1e-15)
        np.testing.assert_array_equal(rotviz.vee(rotviz.hat(w)), w)
    # exp agrees with the matrix the conversions give for the same rotation vector.
    w = np.array([0.3, -1.2, 0.4])
    np.testing.assert_allclose(rotviz.exp(w), rotviz.convert(w, "rotvec", "matrix"), atol=1e-15)


def test_log_refuses_what_is_no_rotation():
    with pytest.raises(rotviz.InputError, match="must be a rotation matrix"):
        rotviz.log(2 * np.eye(3))
    with pytest.raises(rotviz.InputError, match="finite"):
        rotviz.exp([np.inf, 0, 0])


def test_presets_are_the_command_lines():
    listed = subprocess.run([ROTVIZ, "list"], capture_output=True, text=True, check=True)
    names = sorted(line.split()[0] for line in listed.stdout.splitlines())
    assert rotviz.presets() == names
    assert "euler-gimbal" in names


def test_describe_gives_the_parameters_with_their_ranges():
    d = rotviz.describe("euler-gimbal")
    assert d["name"] == "euler-gimbal" and d["title"]
    by_name = {p["name"]: p for p in d["parameters"]}
    assert by_name["sequence"]["type"] == "choice" and "ZYX" in by_name["sequence"]["choices"]
    angles = [p for p in d["parameters"] if p["type"] == "angle"]
    assert angles and all(isinstance(p["default"], float) for p in angles)
    with pytest.raises(rotviz.SceneError, match="euler-gimbl"):
        rotviz.describe("euler-gimbl")
    assert issubclass(rotviz.SceneError, rotviz.Error)


def diff_cli(a, b):
    """`rotviz diff A B`: its exit code and its numbers."""
    run = subprocess.run([ROTVIZ, "diff", a, b], capture_output=True, text=True)
    lines = dict(line.split(": ", 1) for line in run.stdout.splitlines())
    return run.returncode, {
        "identical": lines["identical pixels"] == "yes",
        "largest": int(lines["largest channel difference"]),
        "beyond": int(lines["pixels beyond 3 levels"].split()[0]),
        "rms": float(lines["rms"]),
    }


def test_diff_follows_the_rule_and_numbers_of_rotviz_diff(tmp_path):
    source = os.environ["ROTVIZ_SOURCE"]
    golden = os.path.join(source, "renders", "axis-angle.png")
    a = rotviz.load_png(golden)
    assert a.dtype == np.uint8 and a.shape[2] == 4
    same = rotviz.diff(a, a)
    assert same["identical"] and same["passed"] and same["beyond"] == 0
    b = a.copy()
    b[10:60, 10:60, :3] ^= 0x40  # 2,500 pixels off by 64 levels: beyond the tolerance
    got = rotviz.diff(b, a)
    assert not got["passed"] and got["beyond"] == 2500 and got["largest"] >= 64
    # Two different figures through the command line give the same numbers.
    other = os.path.join(source, "renders", "composition.png")
    code, cli = diff_cli(golden, other)
    ours = rotviz.diff(a, rotviz.load_png(other))
    assert code == 1 and not ours["passed"]
    for key in ("identical", "beyond", "largest"):
        assert cli[key] == ours[key], key
    assert abs(cli["rms"] - ours["rms"]) <= 5e-7


def test_diff_refuses_arrays_that_are_no_images():
    with pytest.raises(ValueError, match=r"H×W×4 uint8"):
        rotviz.diff(np.zeros((4, 4, 3), np.uint8), np.zeros((4, 4, 3), np.uint8))
