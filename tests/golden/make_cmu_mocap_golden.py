#!/usr/bin/python3
"""Test vectors for the CMU-Mocap benchmark protocol, made with Debian's
python3-numpy: the 8 sample starts per test action (RandomState(1234567890)
re-seeded per action, randint(0, n - 75), n = rows after keeping every 2nd),
raw randint draws, and expmap -> rotation matrix -> Euler conversions written
after the reference code (expmap2rotmat / rotmat2euler).

  /usr/bin/python3 tests/golden/make_cmu_mocap_golden.py ../shared/mocap > tests/golden/cmu_mocap.json
"""
import json
import sys

import numpy as np


def expmap2rotmat(r):
    theta = np.linalg.norm(r)
    r0 = np.divide(r, theta + np.finfo(np.float32).eps)
    r0x = np.array([0, -r0[2], r0[1], 0, 0, -r0[0], 0, 0, 0]).reshape(3, 3)
    r0x = r0x - r0x.T
    return np.eye(3, 3) + np.sin(theta) * r0x + (1 - np.cos(theta)) * (r0x).dot(r0x)


def rotmat2euler(R):
    if R[0, 2] == 1 or R[0, 2] == -1:
        E3 = 0
        dlta = np.arctan2(R[0, 1], R[0, 2])
        if R[0, 2] == -1:
            E2 = np.pi / 2
            E1 = E3 + dlta
        else:
            E2 = -np.pi / 2
            E1 = -E3 + dlta
    else:
        E2 = -np.arcsin(R[0, 2])
        E1 = np.arctan2(R[1, 2] / np.cos(E2), R[2, 2] / np.cos(E2))
        E3 = np.arctan2(R[0, 1] / np.cos(E2), R[0, 0] / np.cos(E2))
    return [float(E1), float(E2), float(E3)]


def main():
    data = sys.argv[1]
    out = {"made_by": "tests/golden/make_cmu_mocap_golden.py", "numpy": np.__version__, "actions": {}}
    for action in ["basketball", "jumping", "running", "soccer", "walking", "washwindow"]:
        rows = [l for l in open(f"{data}/prediction/cmu_mocap/test/{action}/{action}_1.txt") if l.strip()]
        n = len(rows[::2])
        rng = np.random.RandomState(1234567890)
        out["actions"][action] = {"n": n, "starts": [int(rng.randint(0, n - 75)) for _ in range(8)]}
    rng = np.random.RandomState(1234567890)
    out["randint_0_1000"] = [int(rng.randint(0, 1000)) for _ in range(20)]
    rng = np.random.RandomState(42)
    out["randint_5_7_seed42"] = [int(rng.randint(5, 7)) for _ in range(20)]
    rs = np.random.RandomState(7)
    cases = []
    for _ in range(20):
        r = rs.uniform(-3, 3, 3)
        cases.append({"expmap": r.tolist(), "euler": rotmat2euler(expmap2rotmat(r))})
    cases.append({"expmap": [0.0, 0.0, 0.0], "euler": rotmat2euler(expmap2rotmat(np.zeros(3)))})
    out["euler"] = cases
    print(json.dumps(out))


if __name__ == "__main__":
    main()
