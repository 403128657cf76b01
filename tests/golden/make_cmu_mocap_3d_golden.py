#!/usr/bin/python3
"""Test vectors for the CMU-Mocap benchmark's 3D joint error, made with
Debian's python3-numpy from the facts of the reference forward kinematics
(LTD's CMU skeleton: 38 joints, its parents, its bone offsets times 70; joint
j's exponential map in columns 3 + 3j .. 5 + 3j of a 117-value row; root
translation and rotation not applied; row vectors: p_child = o_child R_parent
+ p_parent, R_child = R_local R_parent). Error: per predicted frame, the mean
over the 38 joints of the Euclidean distance, averaged over windows.

Writes: the positions of the first kept frame of walking; per action the
zero-velocity error at every predicted frame for the 8 protocol windows (the
last observed frame is start + 49) and for every 35-frame window (10
observed, 25 predicted, stride 1).

  /usr/bin/python3 tests/golden/make_cmu_mocap_3d_golden.py ../shared/mocap > tests/golden/cmu_mocap_3d.json
"""
import json
import sys

import numpy as np

PARENT = [-1, 0, 1, 2, 3, 4, 5, 0, 7, 8, 9, 10, 11, 0, 13, 14, 15, 16, 17, 18, 15, 20, 21, 22, 23, 24, 25, 23, 27,
          15, 29, 30, 31, 32, 33, 34, 32, 36]
OFFSET = 70 * np.array([
    0, 0, 0, 0, 0, 0, 1.65674, -1.80282, 0.62477, 2.5972, -7.13576, 0, 2.49236, -6.8477, 0, 0.19704, -0.54136,
    2.14581, 0, 0, 1.11249, 0, 0, 0, -1.6107, -1.80282, 0.62476, -2.59502, -7.12977, 0, -2.4678, -6.78024, 0,
    -0.23024, -0.63258, 2.13368, 0, 0, 1.11569, 0, 0, 0, 0.01961, 2.0545, -0.14112, 0.01021, 2.06436, -0.05921, 0, 0,
    0, 0.00713, 1.56711, 0.14968, 0.03429, 1.56041, -0.10006, 0.01305, 1.6256, -0.05265, 0, 0, 0, 3.54205, 0.90436,
    -0.17364, 4.86513, 0, 0, 3.35554, 0, 0, 0, 0, 0, 0.66117, 0, 0, 0.53306, 0, 0, 0, 0, 0, 0.5412, 0, 0.5412, 0, 0, 0,
    -3.49802, 0.75994, -0.32616, -5.02649, 0, 0, -3.36431, 0, 0, 0, 0, 0, -0.73041, 0, 0, -0.58887, 0, 0, 0, 0, 0,
    -0.59786, 0, 0.59786]).reshape(38, 3)
ACTIONS = ["basketball", "jumping", "running", "soccer", "walking", "washwindow"]


def rotation(r):
    theta = np.linalg.norm(r)
    k = r / (theta + 1e-7)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K.dot(K)


def positions(row):
    R = [rotation(np.asarray(row[3 + 3 * j:6 + 3 * j], dtype=float)) for j in range(38)]
    p = OFFSET.copy()
    for j in range(1, 38):
        q = PARENT[j]
        if q > 0:  # the root's own rotation and position are not applied
            p[j] = OFFSET[j].dot(R[q]) + p[q]
            R[j] = R[j].dot(R[q])
    return p


def mean_error(xyz, windows):
    """windows: (last observed frame, first predicted frame) pairs; 25 predicted frames each."""
    err = np.zeros(25)
    for last, first in windows:
        for f in range(25):
            err[f] += np.mean(np.linalg.norm(xyz[first + f] - xyz[last], axis=1))
    return (err / len(windows)).tolist()


def main():
    data = sys.argv[1]
    out = {"made_by": "tests/golden/make_cmu_mocap_3d_golden.py", "numpy": np.__version__, "actions": {}}
    for action in ACTIONS:
        rows = [l for l in open(f"{data}/prediction/cmu_mocap/test/{action}/{action}_1.txt") if l.strip()][::2]
        seq = np.array([[float(v) for v in l.strip().rstrip(",").split(",")] for l in rows])
        xyz = np.array([positions(r) for r in seq])
        n = len(seq)
        rng = np.random.RandomState(1234567890)
        starts = [int(rng.randint(0, n - 75)) for _ in range(8)]
        eight = [(s + 49, s + 50) for s in starts]
        every = [(s + 9, s + 10) for s in range(0, n - 35 + 1)]
        out["actions"][action] = {"zero_velocity_8": mean_error(xyz, eight), "zero_velocity_all": mean_error(xyz, every),
                                  "windows_all": len(every)}
        if action == "walking":
            out["walking_frame0_positions"] = xyz[0].tolist()
    print(json.dumps(out))


if __name__ == "__main__":
    main()
