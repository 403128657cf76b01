#!/usr/bin/env bash
# Bad inputs for the CLI tests, derived from the shared real data (never committed).
# usage: make_fixtures.sh DATA_DIR OUT_DIR
set -euo pipefail
data=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
amc=$data/cmu/35/35_01.amc
cp "$data/cmu/35/35.asf" "$out/35.asf"
# Line 10 of 35_01.amc is a bone line ("rhumerus ..."): make a value non-numeric.
awk 'NR==10{$2="abc"} {print}' "$amc" > "$out/35_90.amc"
# Cut the file in the middle of frame 3 (its frame number is on line 64).
head -n 70 "$amc" > "$out/35_91.amc"
# Frame numbers out of order: frame 2's number (line 34) says 5.
awk 'NR==34{$0="5"} {print}' "$amc" > "$out/35_92.amc"
# A BVH whose second frame row lacks a value.
printf 'HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 3 Xposition Yposition Zposition\n\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3\n1 2\n' > "$out/bad.bvh"
printf 'keep me\n' > "$out/saved.bvh"
printf '\x00\x01\x02binary' > "$out/garbage.amc"
# A rig no built-in map fits (a pelvis and one thigh), and a map naming a joint it lacks.
printf 'HIERARCHY\nROOT Pelvis\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tJOINT LeftThigh\n\t{\n\t\tOFFSET 1 -1 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 -4 0\n\t\t}\n\t}\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n' > "$out/odd_rig.bvh"
printf '# the pelvis\nroot Pelvis\nlfemur LeftUpperLeg\n' > "$out/odd_rig.map"
# A rig with Mixamo's joint names (prefix mixamorig:).
python3 "$(dirname "$0")/mixamo_rig.py" "$out/mixamo_rest.bvh"
