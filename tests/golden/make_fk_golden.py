#!/usr/bin/python3
"""Independent reference for ASF/AMC forward kinematics (CMU convention).

Written separately from the C++ code, after the widely used Python AMC parser
convention: C = euler(axis) with static x-y-z axes (Rz @ Ry @ Rx), a bone's
world rotation G = G_parent @ C @ R(dof) @ C^-1 with R built the same way, and
end = end_parent + length * G @ direction. Run with Debian's python3 + numpy:

  /usr/bin/python3 tests/golden/make_fk_golden.py ../shared/mocap > tests/golden/fk_35_01.tsv
"""
import sys

import numpy as np


def rot(axis, deg):
    a = np.deg2rad(deg)
    c, s = np.cos(a), np.sin(a)
    if axis == 0:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == 1:
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def euler_xyz(angles):
    return rot(2, angles[2]) @ rot(1, angles[1]) @ rot(0, angles[0])


def read_asf(path):
    lines = [l.strip() for l in open(path, encoding="latin-1").read().splitlines()]
    bones, parents, children = {}, {}, {}
    i = lines.index(":bonedata") + 1
    while lines[i] != ":hierarchy":
        if lines[i] == "begin":
            b = {"dof": []}
            i += 1
            while lines[i] != "end":
                parts = lines[i].split()
                if parts[0] == "name":
                    b["name"] = parts[1]
                elif parts[0] == "direction":
                    b["direction"] = np.array([float(v) for v in parts[1:4]])
                elif parts[0] == "length":
                    b["length"] = float(parts[1])
                elif parts[0] == "axis":
                    b["axis"] = [float(v) for v in parts[1:4]]
                elif parts[0] == "dof":
                    b["dof"] = parts[1:]
                i += 1
            bones[b["name"]] = b
        i += 1
    i += 2  # ":hierarchy", "begin"
    while lines[i] != "end":
        parts = lines[i].split()
        children[parts[0]] = parts[1:]
        for c in parts[1:]:
            parents[c] = parts[0]
        i += 1
    return bones, children


def read_amc_frames(path, wanted):
    frames, current, number = {}, None, None
    for line in open(path, encoding="latin-1"):
        parts = line.split()
        if not parts or parts[0].startswith("#") or parts[0].startswith(":"):
            continue
        if parts[0].isdigit():
            number = int(parts[0]) - 1
            current = {} if number in wanted else None
            if current is not None:
                frames[number] = current
            continue
        if current is not None:
            current[parts[0]] = [float(v) for v in parts[1:]]
    return frames


def fk(bones, children, frame):
    out = {}
    root = frame["root"]
    out["root"] = (np.array(root[:3]), euler_xyz(root[3:6]))
    stack = ["root"]
    while stack:
        name = stack.pop()
        pos, g = out[name]
        for c in children.get(name, []):
            b = bones[c]
            angles = [0.0, 0.0, 0.0]
            for k, d in enumerate(b["dof"]):
                angles["xyz".index(d[1])] = frame[c][k]
            cm = euler_xyz(b["axis"])
            gc = g @ cm @ euler_xyz(angles) @ np.linalg.inv(cm)
            out[c] = (pos + b["length"] * gc @ b["direction"], gc)
            stack.append(c)
    return out


def main():
    data = sys.argv[1]
    bones, children = read_asf(f"{data}/cmu/35/35.asf")
    wanted = [0, 100, 200, 357]
    frames = read_amc_frames(f"{data}/cmu/35/35_01.amc", set(wanted))
    print("# forward kinematics of cmu/35/35_01.amc with cmu/35/35.asf, made by make_fk_golden.py")
    print("frame\tbone\tx\ty\tz")
    for f in wanted:
        for name, (p, _) in fk(bones, children, frames[f]).items():
            print(f"{f}\t{name}\t{p[0]:.9g}\t{p[1]:.9g}\t{p[2]:.9g}")


if __name__ == "__main__":
    main()
