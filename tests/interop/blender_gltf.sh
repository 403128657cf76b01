#!/usr/bin/env bash
# A real client of our glTF: motiongen converts a CMU clip to .glb, headless
# Blender 3.4 imports it, and its pose bones' heads are compared with
# motiongen's joint positions of the same clip on every frame.
# usage: blender_gltf.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
motiongen=$1 data=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
for clip in cmu/35/35_01.amc cmu/09/09_01.amc; do
  name=$(basename "$clip" .amc)
  "$motiongen" convert "$data/$clip" "$work/$name.glb"
  "$motiongen" convert "$data/$clip" "$work/$name.bvh"
  meta=$("$motiongen" export "$work/$name.bvh" --what positions --dtype float64 -o "$work/$name.npy" --json)
  frames=$(echo "$meta" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["shape"][0])')
  fps=$(echo "$meta" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["fps"])')
  echo "$meta" | /usr/bin/python3 -c 'import json,sys; n=json.load(sys.stdin)["names"]; print(json.dumps([x for x in n if not x.endswith(".end")]))' \
    > "$work/$name.json.joints"
  blender -b --factory-startup --python "$here/blender_gltf.py" -- \
    "$work/$name.glb" "$work/$name.npy" "$fps" "$work/$name.json" > "$work/$name.blender.log" 2>&1 ||
    { cat "$work/$name.blender.log"; exit 1; }
  /usr/bin/python3 - "$work/$name.json" "$frames" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
joints = len(json.load(open(sys.argv[1] + ".joints")))
frames = int(sys.argv[2])
checks = [
    (r["bones"] == joints, f"Blender imported {r['bones']} bones for {joints} joints"),
    (r["frames"] == frames, f"Blender imported {r['frames']} frames of {frames}"),
    (not r["missing"], f"{len(r['missing'])} joints missing by name"),
    (r["worst"] < 1e-4, f"pose bone heads agree with motiongen's joint positions within {r['worst']:.2e} units (limit 1e-4)"),
]
for ok, what in checks:
    print("ok  " if ok else "FAIL", what)
sys.exit(0 if all(ok for ok, _ in checks) else 1)
PY
done
