#!/usr/bin/python3
"""Regenerate scipy_reference.json: reference values from Debian's python3-scipy (1.10).

Run with Debian's interpreter (not a pyenv one), from the repository root:

    /usr/bin/python3 tests/so3/reference/make_reference.py > tests/so3/reference/scipy_reference.json

Contents (all angles in radians, quaternions as [w, x, y, z], matrices row-major, 9 numbers):
  - "matrix_cases": rotation matrices M (uniformly random, angles near 0 and pi, axis-aligned,
    and Euler angles with the middle angle 0 ... 1e-3 from every singularity) with scipy's
    quaternion, rotation vector and as_euler for all 24 sequences, plus whether as_euler warned
    "Gimbal lock detected".
  - "euler_inputs": (seq, angles) and scipy's from_euler matrix, the check that both libraries use
    the same convention (uppercase intrinsic, lowercase extrinsic, angles in letter order).

Where scipy is less accurate than rotviz (tests/so3/test_reference.cpp measures it): scipy 1.10
computes the middle Euler angle with arccos, so near a singularity it loses half the digits
(2.1e-8 for an exact 0 in ZYZ), and it declares gimbal lock within ~1e-7; its reconstructed
matrix is then off by up to ~1e-7 rad. Away from singularities both agree to ~1e-15.
"""
import json
import math
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQUENCES += [s.lower() for s in SEQUENCES]

rng = np.random.default_rng(20240601)


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [float(w), float(x), float(y), float(z)]


def flat(m):
    return [float(v) for v in np.asarray(m).reshape(9)]


def matrix_case(label, m):
    r = Rotation.from_matrix(m)
    euler = {}
    for seq in SEQUENCES:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            angles = r.as_euler(seq)
        euler[seq] = {
            "angles": [float(a) for a in angles],
            "gimbal_warning": any("Gimbal lock" in str(w.message) for w in caught),
        }
    return {
        "label": label,
        "matrix": flat(m),
        "quat": wxyz(r),
        "rotvec": [float(v) for v in r.as_rotvec()],
        "euler": euler,
    }


cases = []
# Uniformly random rotations.
for i, r in enumerate(Rotation.random(120, random_state=12345)):
    cases.append(matrix_case("random %d" % i, r.as_matrix()))
# Angles near 0 and pi about a few axes (rotation vectors -> matrices by scipy).
axes = [np.array(a, float) for a in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [-1, 2, -3])]
for a in axes:
    u = a / np.linalg.norm(a)
    for phi in [0.0, 1e-15, 1e-12, 1e-8, 1e-6, math.pi - 1e-6, math.pi - 1e-9, math.pi - 1e-12,
                math.pi]:
        cases.append(matrix_case("rotvec phi=%r axis=%s" % (phi, a.tolist()),
                                 Rotation.from_rotvec(phi * u).as_matrix()))
# Axis-aligned multiples of 90 degrees (exact matrices).
for k, (axis, quarter) in enumerate([(0, 1), (1, 2), (2, 3), (0, 2)]):
    m = Rotation.from_euler("xyz"[axis], quarter * math.pi / 2).as_matrix()
    cases.append(matrix_case("quarter turns %d about %s" % (quarter, "xyz"[axis]), np.round(m)))
# Middle angle near every singularity, for a few sequences of each family.
for seq in ["ZYZ", "XYX", "zxz", "XYZ", "zyx", "YXZ"]:
    proper = seq[0] == seq[2]
    for mid in ([0.0, math.pi] if proper else [-math.pi / 2, math.pi / 2]):
        inward = -1.0 if mid > 0 else 1.0
        for delta in [0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3]:
            a, c = rng.uniform(-math.pi, math.pi, 2)
            angles = [float(a), mid + inward * delta, float(c)]
            m = Rotation.from_euler(seq, angles).as_matrix()
            cases.append(matrix_case("%s mid=%r delta=%r" % (seq, mid, delta), m))

euler_inputs = []
for seq in SEQUENCES:
    for _ in range(4):
        angles = [float(v) for v in rng.uniform(-math.pi, math.pi, 3)]
        euler_inputs.append({"seq": seq, "angles": angles,
                             "matrix": flat(Rotation.from_euler(seq, angles).as_matrix())})

json.dump({"generator": "tests/so3/reference/make_reference.py",
           "scipy_version": scipy.__version__, "numpy_version": np.__version__,
           "matrix_cases": cases, "euler_inputs": euler_inputs},
          sys.stdout, separators=(",", ":"))
sys.stdout.write("\n")
