#!/usr/bin/env python3
"""Two `recognize --json` answers name the same nearest style, with
calibrated distances within a relative tolerance.
usage: same_recognition.py A.json B.json TOLERANCE"""
import json
import sys

a, b = (json.load(open(p)) for p in sys.argv[1:3])
tolerance = float(sys.argv[3])
if a["nearest_style"] != b["nearest_style"]:
    sys.exit("different styles: %s, %s" % (a["nearest_style"], b["nearest_style"]))
d = abs(a["calibrated"]["distance"] - b["calibrated"]["distance"]) / a["calibrated"]["distance"]
if d >= tolerance:
    sys.exit("distances differ by %.3f (%g, %g)" % (d, a["calibrated"]["distance"], b["calibrated"]["distance"]))
print("same style %s, distances differ by %.2e" % (a["nearest_style"], d))
