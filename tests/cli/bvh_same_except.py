#!/usr/bin/env python3
"""Two BVH files have the same hierarchy and frames, and every channel but
those of the named joints within frames A-B (1-based) is equal to within
TOL. usage: bvh_same_except.py A.bvh B.bvh A-B JOINT,... TOL"""
import sys


def read(path):
    text = open(path).read()
    head, motion = text.split("MOTION")
    joints, channels = [], []
    for line in head.splitlines():
        t = line.split()
        if t[:1] in (["ROOT"], ["JOINT"]):
            joints.append(t[1])
        if t[:1] == ["CHANNELS"]:
            channels += [joints[-1]] * int(t[1])
    rows = [list(map(float, l.split())) for l in motion.splitlines()[3:] if l.strip()]
    return joints, channels, rows


ja, ca, ra = read(sys.argv[1])
jb, cb, rb = read(sys.argv[2])
first, last = (int(x) for x in sys.argv[3].split("-"))
skip = set(sys.argv[4].split(","))
tol = float(sys.argv[5])
if ja != jb or len(ra) != len(rb):
    sys.exit("different hierarchies or frame counts")
worst, changed = 0.0, 0.0
for f, (x, y) in enumerate(zip(ra, rb), 1):
    for c, (u, v) in enumerate(zip(x, y)):
        if first <= f <= last and ca[c] in skip:
            changed = max(changed, abs(u - v))
            continue
        worst = max(worst, abs(u - v))
if worst > tol:
    sys.exit("a channel outside the repair differs by %g" % worst)
print("outside the repair: equal within %g; the repaired joints moved by up to %.3g" % (worst, changed))
