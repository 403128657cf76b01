#!/usr/bin/env python3
"""Writes a BVH rig with Mixamo's standard joint names and proportions (Y up,
centimetres, T-pose, facing +Z, `mixamorig:` prefix, Mixamo's channel order),
one frame of its rest pose. usage: mixamo_rig.py OUT.bvh [PREFIX]"""
import sys

out = sys.argv[1]
prefix = sys.argv[2] if len(sys.argv) > 2 else "mixamorig:"
joints = [("Hips", None, (0, 100, 0)), ("Spine", "Hips", (0, 10, 0.5)), ("Spine1", "Spine", (0, 12, 0)),
          ("Spine2", "Spine1", (0, 13, -0.5)), ("Neck", "Spine2", (0, 15, 0)), ("Head", "Neck", (0, 10, 2)),
          ("HeadTop_End", "Head", (0, 18, 2))]
for side, s in (("Left", 1), ("Right", -1)):
    joints += [(side + "Shoulder", "Spine2", (s * 6, 12, 0)), (side + "Arm", side + "Shoulder", (s * 12, 0, 0)),
               (side + "ForeArm", side + "Arm", (s * 27, 0, 0)), (side + "Hand", side + "ForeArm", (s * 26, 0, 0)),
               (side + "HandThumb1", side + "Hand", (s * 3, -1, 3)),
               (side + "HandThumb2", side + "HandThumb1", (s * 3, 0, 1)),
               (side + "HandIndex1", side + "Hand", (s * 9, 0, 2)),
               (side + "HandIndex2", side + "HandIndex1", (s * 4, 0, 0)),
               (side + "UpLeg", "Hips", (s * 9, -6, 0)), (side + "Leg", side + "UpLeg", (0, -42, 0)),
               (side + "Foot", side + "Leg", (0, -40, 0)), (side + "ToeBase", side + "Foot", (0, -8, 12)),
               (side + "Toe_End", side + "ToeBase", (0, 0, 8))]
children = {}
for name, parent, _ in joints:
    children.setdefault(parent, []).append(name)
offset = {name: o for name, _, o in joints}
lines, channels = ["HIERARCHY"], 0


def emit(name, depth):
    global channels
    pad = "  " * depth
    lines.append(pad + ("ROOT " if depth == 0 else "JOINT ") + prefix + name)
    lines.append(pad + "{")
    lines.append(pad + "  OFFSET %g %g %g" % offset[name])
    if depth == 0:
        lines.append(pad + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
        channels += 6
    else:
        lines.append(pad + "  CHANNELS 3 Zrotation Xrotation Yrotation")
        channels += 3
    for c in children.get(name, []):
        emit(c, depth + 1)
    if not children.get(name):
        lines.extend([pad + "  End Site", pad + "  {", pad + "    OFFSET 0 0 0", pad + "  }"])
    lines.append(pad + "}")


emit("Hips", 0)
lines += ["MOTION", "Frames: 1", "Frame Time: 0.0333333", " ".join(["0"] * channels)]
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
