#!/usr/bin/env bash
# FBX and glTF in: motiongen converts CMU clips to BVH, headless Blender 3.4
# imports each and exports FBX and glTF binary, and motiongen reads those
# through assimp; joint positions against the BVH's by joint name, frame for
# frame (Blender's FBX is in centimetres: 100 x the BVH's units).
# A rig's BVH (the Xia walk, CMU-as-BVH joint names) through Blender's FBX
# comes back as that rig: the built-in map is detected from the FBX's joints.
# usage: blender_scene.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
motiongen=$1 data=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
for clip in cmu/35/35_01.amc cmu/09/09_01.amc; do
  name=$(basename "$clip" .amc)
  "$motiongen" convert "$data/$clip" "$work/$name.bvh" >/dev/null
  blender -b --factory-startup --python "$here/blender_export_scene.py" -- \
    "$work/$name.bvh" "$work/$name.fbx" "$work/$name.glb" > "$work/$name.blender.log" 2>&1 ||
    { cat "$work/$name.blender.log"; exit 1; }
  for f in bvh fbx glb; do
    "$motiongen" export "$work/$name.$f" --what positions --dtype float64 -o "$work/$name.$f.npy" --json \
      > "$work/$name.$f.json"
  done
  /usr/bin/python3 - "$work/$name" <<'PY'
import json, sys
import numpy as np
base = sys.argv[1]
ours = np.load(base + ".bvh.npy")
names = json.load(open(base + ".bvh.json"))["names"]
joints = [n for n in names if not n.endswith(".end")]
ok_all = True
for ext, scale in (("fbx", 100.0), ("glb", 1.0)):
    meta = json.load(open(f"{base}.{ext}.json"))
    theirs = np.load(f"{base}.{ext}.npy") / scale
    missing = [n for n in joints if n not in meta["names"]]
    frames = min(len(ours), len(theirs))
    worst = max(float(np.abs(theirs[:frames, meta["names"].index(n)] - ours[:frames, names.index(n)]).max())
                for n in joints if n not in missing) if len(missing) < len(joints) else float("inf")
    checks = [
        (len(meta["names"]) == len(joints), f"{ext}: {len(meta['names'])} joints read for {len(joints)}"),
        (not missing, f"{ext}: {len(missing)} joints missing by name"),
        (len(theirs) == len(ours), f"{ext}: {len(theirs)} frames read for {len(ours)}"),
        (abs(meta["fps"] - json.load(open(base + ".bvh.json"))["fps"]) < 1e-6, f"{ext}: sampled at {meta['fps']} fps"),
        (worst < 1e-3, f"{ext}: joint positions agree within {worst:.2e} units (limit 1e-3)"),
    ]
    for ok, what in checks:
        print("ok  " if ok else "FAIL", what)
        ok_all = ok_all and ok
sys.exit(0 if ok_all else 1)
PY
done
xia=$data/third-party/xia-neutral_01_000.bvh
blender -b --factory-startup --python "$here/blender_export_scene.py" -- "$xia" "$work/xia.fbx" "$work/xia.glb" \
  > "$work/xia.blender.log" 2>&1 || { cat "$work/xia.blender.log"; exit 1; }
for f in fbx glb; do
  "$motiongen" info "$work/xia.$f" --json | /usr/bin/python3 -c '
import json, sys
j = json.load(sys.stdin)
# The BVH says 120.0048 fps; the FBX keys come at that rate and read as 120 (a whole rate within 1e-4),
# the glTF keys at the Blender scene rate, 120
ok = j["rig"] == "cmu-bvh" and j["frames"] == 327 and abs(j["fps"] - 120.0048) < 0.01
print("ok  " if ok else "FAIL", "%s: rig %s, %d frames at %.4f fps (the BVH: cmu-bvh, 327 at 120.0048)" % (sys.argv[1], j["rig"], j["frames"], j["fps"]))
sys.exit(0 if ok else 1)' "$f"
done
